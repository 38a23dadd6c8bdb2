// `fvpm run SCENE.toml [--set k=v ...] --out DIR [--quiet]`
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "fvpm/geometry.hpp"
#include "fvpm/scene.hpp"
#include "fvpm/simulation.hpp"

int cmd_run(const std::string& scene_path, const std::vector<std::string>& sets, const std::string& out_dir,
            bool quiet) {
  constexpr int exit_ok = 0, exit_bad_input = 2, exit_io = 3, exit_unstable = 4;
  fvpm::Scene scene;
  try {
    scene = fvpm::load_scene(scene_path, sets);
  } catch (const fvpm::SceneError& e) {
    std::cerr << e.what() << "\n";
    return exit_bad_input;
  }
  try {
    fvpm::RunOptions opt;
    opt.out_dir = out_dir;
    opt.quiet = quiet;
    const fvpm::RunResult r = fvpm::run_simulation(scene, opt);
    if (!quiet)
      std::cerr << "done: " << r.steps << " steps, " << r.state.size() << " particles, KE* = " << r.KE_star
                << ", eps_p = " << r.final.eps_p << ", " << r.particle_steps_per_second << " particle-steps/s\n";
    return exit_ok;
  } catch (const fvpm::InstabilityError& e) {
    std::cerr << scene_path << ": " << e.what() << "\n";
    return exit_unstable;
  } catch (const fvpm::GeometryError& e) {
    std::cerr << scene_path << ": " << e.what() << "\n";
    return exit_bad_input;
  } catch (const std::invalid_argument& e) {
    std::cerr << scene_path << ": " << e.what() << "\n";
    return exit_bad_input;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "fvpm run: " << e.what() << "\n";
    return exit_io;
  } catch (const std::runtime_error& e) {  // output folder or file could not be written
    std::cerr << "fvpm run: " << e.what() << "\n";
    return exit_io;
  }
}
