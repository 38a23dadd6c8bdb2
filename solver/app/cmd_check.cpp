// `fvpm check SCENE [--set k=v ...]`. Everything goes to stdout as TOML: the resolved scene, then
// '#' lines (the scene hash, the estimate), so `fvpm check SCENE > resolved.toml` is a scene.
// Exit codes as `fvpm run` at its start: 2 bad input (the scene, or a start the solver refuses:
// particles inside a solid, an unreadable or bad initial.from cloud), 4 unstable at the first stage.
#include "cmd_check.hpp"

#include <iostream>
#include <stdexcept>

#include <fmt/format.h>

#include "fvpm/estimate.hpp"
#include "fvpm/geometry.hpp"
#include "fvpm/physics.hpp"
#include "fvpm/scene.hpp"

int cmd_check(const std::string& path, const std::vector<std::string>& sets) {
  constexpr int exit_ok = 0, exit_bad_input = 2, exit_unstable = 4;
  fvpm::Scene s;
  try {
    s = fvpm::load_scene(path, sets);
  } catch (const fvpm::SceneError& e) {
    std::cerr << e.what() << "\n";
    return exit_bad_input;
  }
  // Before anything is printed: a scene the solver cannot start is refused whole.
  fvpm::RunEstimate est;
  try {
    est = fvpm::estimate_run(s);
  } catch (const fvpm::InstabilityError& e) {
    std::cerr << path << ": " << e.what() << "\n";
    return exit_unstable;
  } catch (const std::runtime_error& e) {  // CloudError, GeometryError, an unreadable initial.from
    std::cerr << path << ": " << e.what() << "\n";
    return exit_bad_input;
  } catch (const std::invalid_argument& e) {  // a start inside a solid or across the symmetry line
    std::cerr << path << ": " << e.what() << "\n";
    return exit_bad_input;
  }
  std::cout << s.to_toml() << fmt::format("# scene_hash: {}\n", fvpm::hash_hex(s.scene_hash()))
            << "# " << fvpm::describe(est) << "\n";
  return exit_ok;
}
