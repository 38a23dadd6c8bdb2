// libFuzzer target: the CSV readers (particle clouds and earlier runs' final.csv). Any input must
// either parse into finite numbers or raise CloudError with a one-line message.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "fvpm/cloud_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::istringstream in(text);
  try {
    const fvpm::Cloud c = fvpm::read_cloud_csv(in, "fuzz.csv");
    for (size_t i = 0; i < c.size(); ++i)
      if (!std::isfinite(c.x[i]) || !std::isfinite(c.y[i]) || !(c.R[i] > 0)) std::abort();
  } catch (const fvpm::CloudError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos) std::abort();
  }
  return 0;
}
