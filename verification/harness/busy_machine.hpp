#pragma once
// A hint for a verification started on a busy machine (reference/cost.md, section 7): libgomp's
// threads spin at every barrier before they sleep, and when other work holds the cores a run that
// uses them all waits 2-14x longer than it needs. Results never depend on it; only the wall time.
#include <optional>
#include <string>

namespace fvpm::verify {

struct MachineLoad {
  double busy_cores = 0;  // cores' worth of other work now (this process sleeps while it is measured)
  int cores = 1;          // the machine's CPUs, as the measurement counts them
  int threads = 1;        // OpenMP threads a large run will use
  bool wait_set = false;  // GOMP_SPINCOUNT or OMP_WAIT_POLICY is set: the user chose the waiting
};

// The one-line hint when a run on `threads` threads would find fewer free cores than that and the
// user has not chosen how OpenMP waits; nothing otherwise.
std::optional<std::string> busy_machine_hint(const MachineLoad& m);

// This machine now: the busy share of all CPUs over `seconds` from /proc/stat (0 busy when it is
// unreadable), the CPUs it lists, omp_get_max_threads() and the two variables. Not the load
// average: after `make verify`'s build it still counts the compilers for a minute.
MachineLoad current_machine_load(double seconds = 0.2);

}  // namespace fvpm::verify
