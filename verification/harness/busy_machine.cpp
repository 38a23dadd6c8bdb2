#include "harness/busy_machine.hpp"

#include <cctype>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <omp.h>

namespace fvpm::verify {

namespace {

// The first line of /proc/stat, "cpu user nice system idle iowait irq softirq steal ...", in clock
// ticks summed over the CPUs; idle and iowait are the idle time. Also the number of cpuN lines.
struct CpuTimes {
  double busy = 0, total = 0;
  int cpus = 0;
  bool ok = false;
};

CpuTimes read_cpu_times() {
  CpuTimes t;
  std::ifstream f("/proc/stat");
  std::string line;
  for (bool first = true; std::getline(f, line); first = false) {
    if (first) {
      std::istringstream in(line);
      std::string name;
      double v[8] = {};
      in >> name;
      for (double& x : v) in >> x;
      if (name != "cpu" || !in) return t;
      for (double x : v) t.total += x;
      t.busy = t.total - v[3] - v[4];
    } else if (line.size() > 3 && line.compare(0, 3, "cpu") == 0 && std::isdigit(static_cast<unsigned char>(line[3]))) {
      ++t.cpus;
    }
  }
  t.ok = t.cpus > 0;
  return t;
}

}  // namespace

std::optional<std::string> busy_machine_hint(const MachineLoad& m) {
  // Half a core of slack for the shell and short-lived tools.
  if (m.wait_set || m.threads < 2 || m.busy_cores + m.threads <= m.cores + 0.5) return std::nullopt;
  return fmt::format(
      "note: the machine is busy ({:.1f} of {} cores) and large runs use {} OpenMP threads, which spin while they "
      "wait; GOMP_SPINCOUNT=1000 halves their wall time under load (README, \"On a busy machine\"); results are the same",
      m.busy_cores, m.cores, m.threads);
}

MachineLoad current_machine_load(double seconds) {
  MachineLoad m;
  const CpuTimes a = read_cpu_times();
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  const CpuTimes b = read_cpu_times();
  if (a.ok && b.ok && b.total > a.total) {
    m.cores = b.cpus;
    m.busy_cores = (b.busy - a.busy) / (b.total - a.total) * b.cpus;
  }
  m.threads = omp_get_max_threads();
  m.wait_set = std::getenv("GOMP_SPINCOUNT") != nullptr || std::getenv("OMP_WAIT_POLICY") != nullptr;
  return m;
}

}  // namespace fvpm::verify
