// The linear line-load response (harness/line_load.hpp, docs/method.md 10.8) against its limits:
// the dispersion root, the step response's ends, the static limit of a slow push, the early-time
// power law, the saturation, and convergence in the time step.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "harness/line_load.hpp"

using namespace fvpm::verify;

TEST_CASE("line load: the wavenumber solves k^3 + k = omega^2", "[line_load]") {
  for (double omega : {0.0, 1e-4, 0.3, 1.0, 7.0, 1e3}) {
    const double k = line_load_wavenumber(omega);
    CHECK(k * k * k + k == Approx(omega * omega).epsilon(1e-12).margin(1e-300));
  }
}

TEST_CASE("line load: the step response rises from 0 to 1/2", "[line_load]") {
  CHECK(line_load_step_response(0.0) == 0.0);
  CHECK(line_load_step_response(1e-3) > 0.0);
  CHECK(line_load_step_response(0.1) < line_load_step_response(1.0));
  // The long-time limit: a held load gives the static depression P / 2.
  CHECK(line_load_step_response(200.0) == Approx(0.5).margin(1e-3));
}

TEST_CASE("line load: a slow push needs the static load P = 2 Z", "[line_load]") {
  // U = 0.01 sqrt(g l_c): the load at Z = 0.2 is within 3% of the static 0.4.
  const std::vector<double> P = line_load_push(0.01, 0.2 / 0.01 / 800, 800);
  CHECK(P.back() / 0.4 == Approx(1.0).margin(0.03));
  // The excess over static falls with the speed.
  const double Z = 0.175;
  double excess_before = 1e9;
  for (double U : {3.3, 1.0, 0.3, 0.1}) {
    const double excess = line_load_push_force(U, Z) - saturated_line_force(2.0 * Z);
    CHECK(excess > 0.0);
    CHECK(excess < excess_before);
    excess_before = excess;
  }
}

TEST_CASE("line load: early in a push P grows as U^(2/3) Z^(1/3)", "[line_load]") {
  const double U = 1.0, dt = 2e-5;
  const std::vector<double> P = line_load_push(U, dt, 1000);  // Z up to 0.02
  const double a = P[250] / (std::cbrt(U * U) * std::cbrt(U * 250 * dt));
  const double b = P[1000] / (std::cbrt(U * U) * std::cbrt(U * 1000 * dt));
  CHECK(a == Approx(b).epsilon(0.05));
}

TEST_CASE("line load: the saturated force is P at small P and at most 2", "[line_load]") {
  CHECK(saturated_line_force(1e-6) == Approx(1e-6).epsilon(1e-9));
  CHECK(saturated_line_force(1e6) < 2.0);
  CHECK(saturated_line_force(1e6) == Approx(2.0).epsilon(1e-9));
}

TEST_CASE("line load: the push force converges with the time step", "[line_load]") {
  for (double U : {0.3, 1.0, 3.3}) {
    const double coarse = line_load_push_force(U, 0.175, 400), fine = line_load_push_force(U, 0.175, 800);
    CHECK(fine == Approx(coarse).epsilon(1e-3));
  }
}

TEST_CASE("line load coupled to a body: a slow light body floats, a fast one sinks", "[line_load]") {
  const double sink_depth = 2.0 * std::sin(0.5 * 100.0 * M_PI / 180.0);
  const LineLoadImpact slow = line_load_impact(0.36, 0.5, sink_depth, 4e-3, 10.0);
  CHECK_FALSE(slow.sinks);
  CHECK(slow.max_depth < sink_depth);
  const LineLoadImpact fast = line_load_impact(0.36, 10.0, sink_depth, 4e-3, 10.0);
  CHECK(fast.sinks);
  CHECK(fast.t_decided < sink_depth / 5.0);  // it still moves at more than half its speed
}

TEST_CASE("line load coupled to a body: heavier than the largest pull sinks from rest", "[line_load]") {
  // The saturated force never exceeds 2 sigma, so W = 2.5 accelerates downward at any speed.
  CHECK(line_load_impact(2.5, 1e-3, 1.0, 4e-3, 10.0).sinks);
}

TEST_CASE("line load coupled to a body: the critical F falls with W and converges in dt", "[line_load]") {
  const double sink_depth = 2.0 * std::sin(0.5 * 100.0 * M_PI / 180.0);
  const double light = line_load_critical_froude(0.36, sink_depth, 1e-3, 4e-3, 10.0);
  const double heavy = line_load_critical_froude(1.0, sink_depth, 1e-3, 4e-3, 10.0);
  CHECK(heavy < light);
  CHECK(line_load_critical_froude(0.36, sink_depth, 1e-3, 2e-3, 10.0) == Approx(light).epsilon(3e-3));
}
