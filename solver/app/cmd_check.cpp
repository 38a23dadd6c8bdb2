// `fvpm check SCENE [--set k=v ...]`. Everything goes to stdout as TOML: the resolved scene, then
// '#' lines (the scene hash, the estimate), so `fvpm check SCENE > resolved.toml` is a scene.
// Exit codes as `fvpm run` at its start: 2 bad input (the scene, or a start the solver refuses:
// particles inside a solid, a bad initial.from cloud, an absurd time step), 3 a file that cannot be
// read, 4 unstable at the first stage.
#include "cmd_check.hpp"

#include <iostream>

#include <fmt/format.h>

#include "failure.hpp"
#include "fvpm/estimate.hpp"
#include "fvpm/geometry.hpp"
#include "fvpm/physics.hpp"
#include "fvpm/scene.hpp"

int cmd_check(const std::string& path, const std::vector<std::string>& sets) {
  try {
    const fvpm::Scene s = fvpm::load_scene(path, sets);
    // Before anything is printed: a scene the solver cannot start is refused whole.
    const fvpm::RunEstimate est = fvpm::estimate_run(s);
    std::cout << s.to_toml() << fmt::format("# scene_hash: {}\n", fvpm::hash_hex(s.scene_hash())) << "# "
              << fvpm::describe(est) << "\n";
    return fvpm::exit_ok;
  } catch (...) {
    return report_failure("check", path);
  }
}
