#pragma once
// A hint for a verification started on a busy machine (reference/cost.md, section 7): libgomp's
// threads spin at every barrier before they sleep, and when other work holds the cores a run that
// uses them all waits 2-14x longer than it needs. Results never depend on it; only the wall time.
#include <optional>
#include <string>

namespace fvpm::verify {

struct MachineLoad {
  double load1 = 0;      // 1-minute load average: runnable processes, ours not yet among them
  int cores = 1;         // processors this process may run on
  int threads = 1;       // OpenMP threads a large run will use
  bool wait_set = false;  // GOMP_SPINCOUNT or OMP_WAIT_POLICY is set: the user chose the waiting
};

// The one-line hint when a run on `threads` threads would find fewer free cores than that (other
// work of load1 cores beside it) and the user has not chosen how OpenMP waits; nothing otherwise.
std::optional<std::string> busy_machine_hint(const MachineLoad& m);

// This machine now: /proc/loadavg (load 0 when unreadable), omp_get_num_procs(),
// omp_get_max_threads() and the two variables.
MachineLoad current_machine_load();

}  // namespace fvpm::verify
