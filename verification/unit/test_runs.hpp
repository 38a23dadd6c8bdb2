#pragma once
// In-memory solver runs for unit tests: the vella_impact case scene to edit, and run options that
// write no output folder and print no progress line.
#include <string>

#include "fvpm/scene.hpp"
#include "fvpm/simulation.hpp"

namespace fvpm::test {

inline RunOptions quiet_in_memory() {
  RunOptions o;
  o.quiet = true;
  return o;
}

// The case's scene with progress off; the caller edits it and calls validate_scene.
inline Scene impact_case_scene() {
  return load_scene(std::string(FVPM_SOURCE_DIR) + "/verification/cases/vella_impact/vella_impact.toml", {"output.progress=false"});
}

}  // namespace fvpm::test
