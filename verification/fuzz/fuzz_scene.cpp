// libFuzzer target: the scene parser. Any input must either parse or raise SceneError (one-line
// message); a parsed scene must survive its own round trip through to_toml().
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fvpm/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  fvpm::Scene scene;
  try {
    scene = fvpm::parse_scene(text, "fuzz.toml");
  } catch (const fvpm::SceneError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos) std::abort();  // one line only
    return 0;
  }
  const fvpm::Scene again = fvpm::parse_scene(scene.to_toml(), "roundtrip.toml");
  if (!(again == scene)) std::abort();
  return 0;
}
