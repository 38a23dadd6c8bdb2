#pragma once
// One run of a scene: set-up, time loop, diagnostics, outputs. Used by `fvpm run` and, in
// process, by the verification cases.
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "fvpm/run_state.hpp"
#include "fvpm/scene.hpp"

namespace fvpm {

struct RunOptions {
  std::filesystem::path out_dir;  // empty: keep results in memory only
  bool quiet = false;             // no progress line, no timer table
  std::vector<double> capture_times;  // [s] keep the particle positions at these times in memory
  // Checkpoints (checkpoint.hpp) go to out_dir/checkpoint.bin, every checkpoint_every steps and
  // whenever the run stops early (walltime, stop_at_step, stop_signal).
  long checkpoint_every = 0;      // [steps] 0: only when stopping early
  std::filesystem::path restart;  // continue from this checkpoint (it must be of this scene)
  double walltime = 0;            // [s] > 0: stop with a checkpoint before this much wall time
  long stop_at_step = -1;         // >= 0: stop with a checkpoint at the start of this step
  // Non-zero (a signal number, set by the caller's signal handler): finish the step in progress,
  // checkpoint, write the outputs so far and stop. The library installs no handler itself.
  const volatile std::sig_atomic_t* stop_signal = nullptr;
};

// Runs the scene. Throws InstabilityError (after writing a last snapshot when out_dir is set),
// CheckpointError for a restart file that is refused (before anything is written).
RunResult run_simulation(const Scene& scene, const RunOptions& options = {});

}  // namespace fvpm
