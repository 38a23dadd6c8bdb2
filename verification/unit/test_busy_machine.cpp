#include <catch2/catch.hpp>

#include "harness/busy_machine.hpp"

using fvpm::verify::busy_machine_hint;
using fvpm::verify::MachineLoad;

TEST_CASE("busy_machine_hint: only when a run's threads find fewer free cores and the waiting is the default",
          "[busy_machine]") {
  CHECK_FALSE(busy_machine_hint({0.2, 2, 2, false}));  // quiet
  CHECK_FALSE(busy_machine_hint({0.5, 2, 2, false}));  // the slack: a shell and a build tool
  const auto hint = busy_machine_hint({2.0, 2, 2, false});  // two other processes on two cores
  REQUIRE(hint);
  CHECK(hint->find("busy (2.0 of 2 cores)") != std::string::npos);
  CHECK(hint->find("GOMP_SPINCOUNT=1000") != std::string::npos);
  CHECK_FALSE(busy_machine_hint({2.0, 2, 2, true}));   // the user chose how OpenMP waits
  CHECK_FALSE(busy_machine_hint({2.0, 2, 1, false}));  // one thread never waits at a barrier
  CHECK_FALSE(busy_machine_hint({2.0, 16, 8, false}));  // enough free cores for the threads
  CHECK(busy_machine_hint({9.0, 16, 8, false}));
}

TEST_CASE("current_machine_load: a busy share within the machine's CPUs", "[busy_machine]") {
  const MachineLoad m = fvpm::verify::current_machine_load(0.05);
  CHECK(m.cores >= 1);
  CHECK(m.busy_cores >= 0.0);
  CHECK(m.busy_cores <= m.cores + 1e-9);
  CHECK(m.threads >= 1);
}
