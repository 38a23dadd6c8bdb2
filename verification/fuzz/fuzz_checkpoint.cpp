// libFuzzer target: the checkpoint decoder. Any input must either be refused with a one-line
// CheckpointError, or decode to a state a step can start from (finite, positive masses and radii)
// that encodes back to the same bytes.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "fvpm/checkpoint.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    const fvpm::Checkpoint c = fvpm::decode_checkpoint(bytes, "fuzz.bin");
    const fvpm::ParticleState& s = c.run.s;
    if (s.x.empty() || !std::isfinite(c.run.t)) std::abort();
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !(s.m[i] > 0) || !(s.R[i] > 0)) std::abort();
    if (fvpm::encode_checkpoint(c.run, c.scene_hash) != bytes) std::abort();
  } catch (const fvpm::CheckpointError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos) std::abort();
  }
  return 0;
}
