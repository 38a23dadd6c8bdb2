// Quasi-static reference models of the cylinder-impact case (verification/harness/vella_model.hpp)
// against the tables of docs/method.md 10.3-10.5, their R -> 0 limits and the time-dependent point-load ODE.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "harness/vella_model.hpp"

using namespace fvpm::verify;

namespace {

constexpr double kPi = std::numbers::pi;

double deg(double d) { return d * kPi / 180.0; }

// R -> 0 limit of the fixed-angle model: the contact line carries the whole load, alpha = beta -
// (pi - theta) runs over [0, theta], Z = 2 sin(alpha/2) and G(alpha) = (8/3)[1 - cos^3(alpha/2)] - W Z
// peaks at the unstable equilibrium 2 sin alpha = W on the falling branch, or at alpha = theta if the
// menisci meet first.
double fixed_angle_R0(double W, double theta) {
  const double a = std::min(theta, kPi - std::asin(W / 2));
  const double c = std::cos(a / 2);
  return std::sqrt(2.0 * (8.0 / 3.0 * (1.0 - c * c * c) - 2.0 * W * std::sin(a / 2)) / W);
}

struct TableRow {
  double W, point_load;
  double F[3][3];  // [R = 0.02, 0.1, 0.2][theta = 90, 110, 150 deg]
};

// docs/method.md 10.4.
const std::vector<TableRow> kFixedAngleTable = {
    {0.20, 4.76, {{3.84, 4.35, 4.84}, {4.06, 4.66, 5.30}, {4.43, 5.12, 5.94}}},
    {0.36, 3.29, {{2.63, 3.01, 3.35}, {2.78, 3.23, 3.71}, {3.04, 3.57, 4.19}}},
    {0.60, 2.22, {{1.73, 2.02, 2.27}, {1.83, 2.19, 2.56}, {2.03, 2.46, 2.94}}},
    {1.00, 1.17, {{0.79, 1.05, 1.23}, {0.84, 1.18, 1.49}, {1.01, 1.41, 1.82}}},
};
const double kTableR[3] = {0.02, 0.1, 0.2};
const double kTableTheta[3] = {90, 110, 150};

}  // namespace

TEST_CASE("point load: critical Froude number, docs/method.md 10.3 table", "[vella]") {
  const std::vector<std::pair<double, double>> table = {{0.1, 7.02}, {0.2, 4.76}, {0.3, 3.71}, {0.36, 3.29},
                                                        {0.5, 2.58}, {0.75, 1.77}, {1.0, 1.17}, {1.2, 0.71}};
  for (const auto& [W, Fc] : table) {
    INFO("W = " << W);
    CHECK(critical_froude_point_load(W) == Approx(Fc).margin(0.01));
  }
  // Closed form at W = 0.36 (Z_u^2 = 2 + sqrt(4 - 0.1296)), and the small-W expansion.
  CHECK(point_load_unstable_depth(0.36) == Approx(std::sqrt(2 + std::sqrt(4 - 0.1296))).epsilon(1e-14));
  CHECK(critical_froude_point_load(0.36) == Approx(3.28941).margin(1e-5));
  CHECK(critical_froude_point_load(1e-3) == Approx(point_load_small_W(1e-3)).epsilon(1e-6));
  CHECK(critical_froude_point_load(0.05) / point_load_small_W(0.05) == Approx(1.0).margin(1e-4));
}

TEST_CASE("point load: sinks at rest from W = 1.3625, below the static limit 2", "[vella]") {
  const double Ws = point_load_sinking_weight();
  CHECK(Ws == Approx(1.3625).margin(1e-4));
  CHECK(point_load_barrier(Ws) == Approx(0.0).margin(1e-12));
  CHECK(critical_froude_point_load(Ws * (1 - 1e-6)) > 0);
  CHECK(critical_froude_point_load(Ws * (1 + 1e-6)) == 0);
  CHECK(critical_froude_point_load(1.9) == 0);
  CHECK(critical_froude_point_load(2.5) == 0);
}

TEST_CASE("critical Froude number decreases with W", "[vella]") {
  double prev = critical_froude_point_load(0.05);
  for (double W = 0.1; W < 1.36; W += 0.05) {
    const double F = critical_froude_point_load(W);
    CHECK(F < prev);
    prev = F;
  }
  for (double R : {0.02, 0.1, 0.2})
    for (double theta : {90.0, 110.0, 150.0})
      for (ImpactStart start : {ImpactStart::first_touch, ImpactStart::flat_until_contact_angle}) {
        INFO("R = " << R << ", theta = " << theta);
        double last = critical_froude_fixed_angle(0.1, R, deg(theta), start);
        for (double W = 0.2; W <= 1.2; W += 0.1) {
          const double F = critical_froude_fixed_angle(W, R, deg(theta), start);
          CHECK(F < last);
          last = F;
        }
      }
}

TEST_CASE("point-load ODE: floats just below F_c, sinks just above, conserves energy", "[vella]") {
  for (double W : {0.2, 0.36, 1.0}) {
    INFO("W = " << W);
    const double Fc = critical_froude_point_load(W), Zu = point_load_unstable_depth(W);
    const PointLoadOptions opt{.t_max = 100.0, .dt_out = 0.01};
    const PointLoadTrajectory below = integrate_point_load(W, Fc * (1 - 1e-3), opt);
    CHECK_FALSE(below.sinks);
    CHECK(below.t_turn > 0);
    CHECK(below.Z_max < Zu);
    CHECK(below.t.back() == Approx(opt.t_max));  // oscillates to the end
    const PointLoadTrajectory above = integrate_point_load(W, Fc * (1 + 1e-3), opt);
    CHECK(above.sinks);
    CHECK(above.t_turn < 0);
    CHECK(above.t_unstable > 0);
    CHECK(above.t_fail > above.t_unstable);
    CHECK(above.Z.back() == Approx(2.0).margin(1e-9));

    // 1/2 W Z'^2 - W Z + (8/3)[1 - (1 - Z^2/4)^(3/2)] = 1/2 W F^2 along the floating trajectory.
    const double F = below.Zdot.front();
    double worst = 0;
    for (size_t i = 0; i < below.t.size(); ++i) {
      const double Z = below.Z[i], q = 1 - Z * Z / 4;
      const double E = 0.5 * W * below.Zdot[i] * below.Zdot[i] - W * Z + 8.0 / 3.0 * (1 - q * std::sqrt(q));
      worst = std::max(worst, std::abs(E - 0.5 * W * F * F));
    }
    CHECK(worst < 1e-7);
  }
  // Released at rest: floats below the sinking weight, sinks above it.
  const double Ws = point_load_sinking_weight();
  CHECK_FALSE(integrate_point_load(Ws * 0.99, 0.0, {.t_max = 100.0}).sinks);
  CHECK(integrate_point_load(Ws * 1.01, 0.0, {.t_max = 100.0}).sinks);
  CHECK(integrate_point_load(2.5, 0.0).t_fail > 0);
}

// An independent table of the flat-start variant: the interface stays flat until the contact angle
// is reached (ImpactStart::flat_until_contact_angle, up to the small buoyancy of that phase, which
// it leaves out); docs/method.md 10.4 lists the default first-touch start, within 0.045 of it.
TEST_CASE("fixed contact angle: the flat-start table, and the first-touch start near it", "[vella]") {
  for (const TableRow& row : kFixedAngleTable) {
    CHECK(critical_froude_point_load(row.W) == Approx(row.point_load).margin(0.01));
    for (int r = 0; r < 3; ++r)
      for (int t = 0; t < 3; ++t) {
        INFO("W = " << row.W << ", R = " << kTableR[r] << ", theta = " << kTableTheta[t]);
        const double theta = deg(kTableTheta[t]);
        CHECK(critical_froude_fixed_angle(row.W, kTableR[r], theta, ImpactStart::flat_until_contact_angle) ==
              Approx(row.F[r][t]).margin(0.01));
        // Starting on the equilibrium family at first touch lowers F_c by up to 0.04 (largest at
        // R = 0.2, theta = 90 deg, where the first phase R (1 + cos theta) is longest).
        CHECK(critical_froude_fixed_angle(row.W, kTableR[r], theta) == Approx(row.F[r][t]).margin(0.045));
      }
  }
  // Pinned values of the default start (first touch), docs/method.md 10.4 geometry.
  CHECK(critical_froude_fixed_angle(0.2, 0.2, deg(90)) == Approx(4.393).margin(2e-3));
  CHECK(critical_froude_fixed_angle(0.36, 0.2, deg(90)) == Approx(3.018).margin(2e-3));
  CHECK(critical_froude_fixed_angle(1.0, 0.2, deg(90)) == Approx(0.978).margin(2e-3));
  CHECK(critical_froude_fixed_angle(0.36, 0.1, deg(110)) == Approx(3.225).margin(2e-3));
}

TEST_CASE("fixed contact angle: R -> 0 limits", "[vella]") {
  // theta = pi is the point load; the approach is linear in R.
  for (double W : {0.2, 0.36, 1.0}) {
    INFO("W = " << W);
    CHECK(critical_froude_fixed_angle(W, 0.0, kPi) == Approx(critical_froude_point_load(W)).epsilon(1e-9));
    const double Fc = critical_froude_point_load(W);
    const double d3 = critical_froude_fixed_angle(W, 1e-3, kPi) - Fc;
    const double d4 = critical_froude_fixed_angle(W, 1e-4, kPi) - Fc;
    CHECK(std::abs(d4) < 2e-3);
    CHECK(d3 / d4 == Approx(10.0).epsilon(0.05));
  }
  // Other angles: the closed form, with the maximum at the menisci meeting (theta = 90 deg) or at the
  // unstable equilibrium (theta = 150 deg, W = 1: 2 sin alpha = W at alpha = 150 deg exactly).
  for (double theta : {90.0, 110.0, 150.0, 170.0})
    for (double W : {0.2, 0.6, 1.0})
      for (ImpactStart start : {ImpactStart::first_touch, ImpactStart::flat_until_contact_angle}) {
        INFO("theta = " << theta << ", W = " << W);
        CHECK(critical_froude_fixed_angle(W, 1e-5, deg(theta), start) ==
              Approx(fixed_angle_R0(W, deg(theta))).margin(2e-4));
      }
}

TEST_CASE("full-pull bound: above every quasi-static model in the point-body limit", "[vella]") {
  // sqrt(2 d_s (2 - W) / W) with d_s = 2 sin(50 deg) = 1.532 l_c at W = 0.36: 3.736.
  CHECK(full_pull_froude_bound(0.36, deg(100)) == Approx(3.7362).margin(1e-4));
  CHECK(full_pull_froude_bound(2.0, deg(100)) == 0.0);
  // A static meniscus never pulls harder than 2 sigma, so the models stay below the bound.
  for (double theta : {90.0, 100.0, 150.0})
    for (double W : {0.1, 0.36, 0.6, 1.0, 1.3}) {
      INFO("theta = " << theta << ", W = " << W);
      CHECK(critical_froude_fixed_angle(W, 1e-3, deg(theta)) < full_pull_froude_bound(W, deg(theta)));
    }
  for (double W : {0.1, 0.36, 1.0}) CHECK(critical_froude_point_load(W) < full_pull_froude_bound(W, kPi));
}

TEST_CASE("fixed-angle work: the energy integral the critical Froude number is built from", "[vella]") {
  const double theta = deg(100);
  for (double R : {0.03, 0.2}) {
    INFO("R = " << R);
    CHECK(fixed_angle_work(-R, R, theta) == 0.0);
    CHECK(fixed_angle_work(-2.0, R, theta) == 0.0);
    // Its slope is the force at that depth.
    for (double beta : {1.6, 2.2, 2.8}) {
      const double Z = fixed_angle_centre_depth(beta, R, theta), h = 1e-4;
      const double slope = (fixed_angle_work(Z + h, R, theta) - fixed_angle_work(Z - h, R, theta)) / (2 * h);
      CHECK(slope == Approx(fixed_angle_force(beta, R, theta)).epsilon(1e-6));
    }
    // F > W from low on the path up to beta = pi for these weights, so the barrier
    // 1/2 W F_c^2 is the net work at the menisci-meet state.
    const double Z_meet = fixed_angle_centre_depth(kPi, R, theta);
    for (double W : {0.2, 0.36, 0.6, 1.0}) {
      INFO("W = " << W);
      const double Fc = critical_froude_fixed_angle(W, R, theta);
      CHECK(0.5 * W * Fc * Fc == Approx(fixed_angle_work(Z_meet, R, theta) - W * (Z_meet + R)).epsilon(1e-9));
    }
    CHECK_THROWS_AS(fixed_angle_work(Z_meet + 1e-3, R, theta), std::invalid_argument);
  }
}

TEST_CASE("static floating: docs/method.md 10.5 table and the R -> 0 limits", "[vella]") {
  const double R[6] = {0, 0.05, 0.1, 0.2, 0.5, 1.0};
  const std::vector<std::pair<double, std::vector<double>>> table = {
      {80, {1.970, 1.977, 2.001, 2.101, 2.874, 5.530}},
      {90, {2.000, 2.013, 2.049, 2.186, 3.051, 5.809}},
      {110, {2.000, 2.059, 2.137, 2.350, 3.382, 6.330}},
      {130, {2.000, 2.099, 2.214, 2.489, 3.662, 6.765}},
  };
  for (const auto& [theta, W] : table)
    for (int i = 0; i < 6; ++i) {
      INFO("theta = " << theta << ", R = " << R[i]);
      CHECK(static_W_max(R[i], deg(theta)) == Approx(W[i]).margin(1e-3));
    }
  for (double theta : {30.0, 60.0, 80.0, 90.0, 120.0, 180.0}) {
    INFO("theta = " << theta);
    const double limit = theta >= 90 ? 2.0 : 2.0 * std::sin(deg(theta));
    CHECK(static_W_max(0.0, deg(theta)) == Approx(limit).margin(1e-10));
    CHECK(static_W_max(1e-6, deg(theta)) == Approx(limit).margin(1e-5));
  }
  // The maximum is a maximum of static_W, and beats the ends and a fine scan.
  for (double theta : {80.0, 130.0})
    for (double r : {0.1, 1.0}) {
      const double Wm = static_W_max(r, deg(theta)), lo = std::max(0.0, kPi - deg(theta));
      double scan = 0;
      for (int i = 0; i <= 20000; ++i) scan = std::max(scan, static_W(lo + (kPi - lo) * i / 20000, r, deg(theta)));
      CHECK(Wm >= scan - 1e-12);
      CHECK(Wm == Approx(scan).margin(1e-7));
    }
  // psi = pi - theta: flat interface, only the circular segment below the undisturbed level.
  CHECK(static_W(kPi / 2, 0.5, deg(90)) == Approx(0.25 * kPi / 2).epsilon(1e-14));
}

TEST_CASE("fixed angle in a finite bath: the level rises by F / L_b", "[vella]") {
  const double theta = deg(100), R = 0.03;
  // A bath wide enough is the infinite bath.
  for (double W : {0.2, 0.36, 1.0})
    CHECK(critical_froude_fixed_angle(W, R, theta, ImpactStart::first_touch, 1e9) ==
          Approx(critical_froude_fixed_angle(W, R, theta)).epsilon(1e-6));
  // The menisci meet higher up, by F(pi) / L_b.
  CHECK(fixed_angle_datum_depth(kPi, R, theta, 4.0) ==
        Approx(fixed_angle_centre_depth(kPi, R, theta) - fixed_angle_force(kPi, R, theta) / 4.0).epsilon(1e-14));
  // A light body is stopped less: its sink depth comes closer (F_c falls with the bath width).
  CHECK(critical_froude_fixed_angle(0.2, R, theta, ImpactStart::first_touch, 4.0) <
        critical_froude_fixed_angle(0.2, R, theta, ImpactStart::first_touch, 8.0));
  CHECK(critical_froude_fixed_angle(0.2, R, theta, ImpactStart::first_touch, 8.0) < critical_froude_fixed_angle(0.2, R, theta));
}

TEST_CASE("fixed angle in a finite bath: the force at a depth below the initial level", "[vella]") {
  const double theta = deg(100), R = 0.2;
  // The inverse of the datum depth along the path.
  for (double beta : {1.6, 2.2, 2.9}) {  // first touch is at beta ~ pi - theta = 1.40
    const double z = fixed_angle_datum_depth(beta, R, theta, 4.0);
    CHECK(fixed_angle_force_at_depth(z, R, theta, 4.0) == Approx(fixed_angle_force(beta, R, theta)).epsilon(1e-9));
  }
  // The level rise puts the body deeper in the liquid at the same depth below the initial level,
  // so the static force there is larger.
  for (double z : {0.2, 0.5, 0.9})
    CHECK(fixed_angle_force_at_depth(z, R, theta, 4.0) > fixed_angle_force_at_depth(z, R, theta, 1e12));
  CHECK_THROWS_AS(fixed_angle_force_at_depth(5.0, R, theta, 4.0), std::invalid_argument);
}
