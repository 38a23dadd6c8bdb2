#pragma once
// Solver runs for unit tests: the vella_impact case scene to edit, run options that write no
// output folder and print no progress line, and a quiet run into a folder.
#include <filesystem>
#include <string>

#include "fvpm/scene.hpp"
#include "fvpm/simulation.hpp"

namespace fvpm::test {

inline RunOptions quiet_in_memory() {
  RunOptions o;
  o.quiet = true;
  return o;
}

// A quiet run into `out`, stopped at `stop_at_step` (>= 0) or continued from `restart`.
inline RunResult run_into(const Scene& scene, const std::filesystem::path& out, long stop_at_step = -1,
                          const std::filesystem::path& restart = {}) {
  RunOptions opt;
  opt.out_dir = out;
  opt.quiet = true;
  opt.stop_at_step = stop_at_step;
  opt.restart = restart;
  return run_simulation(scene, opt);
}

// The case's scene with progress off; the caller edits it and calls validate_scene.
inline Scene impact_case_scene() {
  return load_scene(std::string(FVPM_SOURCE_DIR) + "/verification/cases/vella_impact/vella_impact.toml", {"output.progress=false"});
}

}  // namespace fvpm::test
