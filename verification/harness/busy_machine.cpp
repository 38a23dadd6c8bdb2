#include "harness/busy_machine.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include <fmt/format.h>
#include <omp.h>

namespace fvpm::verify {

std::optional<std::string> busy_machine_hint(const MachineLoad& m) {
  // Half a core of slack: a load average carries the shell and short-lived tools.
  if (m.wait_set || m.threads < 2 || m.load1 + m.threads <= m.cores + 0.5) return std::nullopt;
  return fmt::format(
      "note: the machine is busy (load {:.1f} on {} cores) and large runs use {} OpenMP threads, which spin while they "
      "wait; GOMP_SPINCOUNT=1000 halves their wall time under load (README, \"On a busy machine\"); results are the same",
      m.load1, m.cores, m.threads);
}

MachineLoad current_machine_load() {
  MachineLoad m;
  std::ifstream f("/proc/loadavg");
  if (!(f >> m.load1)) m.load1 = 0;
  m.cores = std::max(1, omp_get_num_procs());  // the processors this process may run on
  m.threads = omp_get_max_threads();
  m.wait_set = std::getenv("GOMP_SPINCOUNT") != nullptr || std::getenv("OMP_WAIT_POLICY") != nullptr;
  return m;
}

}  // namespace fvpm::verify
