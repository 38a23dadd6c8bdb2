// Energy budget of an impact trajectory (verification/harness/impact_energy.hpp), on trajectories
// whose integrals are known in closed form.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "harness/impact_energy.hpp"
#include "harness/vella_model.hpp"

using namespace fvpm::verify;

namespace {

// A body of weight W entering at F against a constant liquid force F0 > W: depth z(t) = z0 + F t -
// a t^2 / 2 with a = F0 / W - 1, sampled every dt up to t_end (columns as TrajectoryColumn).
Rows constant_force_trajectory(double W, double F, double F0, double z0, double dt, double t_end) {
  Rows rows;
  const double a = F0 / W - 1.0;
  for (double t = 0; t <= t_end + 1e-12; t += dt)
    rows.push_back({t, z0 + F * t - 0.5 * a * t * t, F - a * t, F0, 1.0, 0.1 * t});
  return rows;
}

}  // namespace

TEST_CASE("centred_mean: constants, ramps and the window flags", "[impact_energy]") {
  Rows rows;
  for (int k = 0; k <= 100; ++k) rows.push_back({0.01 * k, 3.0, 2.0 * k});
  std::vector<bool> full;
  // Window edges between rows (0.0525 each side), so rounding of the times cannot tip a row in or out.
  const std::vector<double> c = centred_mean(rows, 1, 0.105, &full);
  const std::vector<double> ramp = centred_mean(rows, 2, 0.105);
  REQUIRE(c.size() == rows.size());
  REQUIRE(full.size() == rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) CHECK(c[k] == Approx(3.0));
  // A whole window is symmetric about its row, so a linear column keeps its value.
  for (std::size_t k = 10; k <= 90; ++k) CHECK(ramp[k] == Approx(rows[k][2]));
  CHECK_FALSE(full.front());
  CHECK_FALSE(full.back());
  CHECK(full[50]);
  CHECK(ramp.front() < rows[5][2]);  // cut at the start: only later rows
}

TEST_CASE("impact_energy: a constant resisting force closes the body's balance", "[impact_energy]") {
  const double W = 0.36, F = 3.0, F0 = 2.0, R = 0.03, theta = 100.0 * std::numbers::pi / 180.0;
  const double a = F0 / W - 1.0, t_stop = F / a;  // deepest point
  const Rows tr = constant_force_trajectory(W, F, F0, -R, t_stop / 200.0, 1.2 * t_stop);
  const std::vector<double> G = net_work(tr, W);
  REQUIRE(G.size() == tr.size());
  CHECK(G.front() == 0.0);
  for (std::size_t k = 0; k < tr.size(); k += 37) CHECK(G[k] == Approx((F0 - W) * (tr[k][kDepth] + R)).margin(1e-12));

  const ImpactEnergy e = impact_energy(tr, W, F, R, theta);
  const double z_max = -R + 0.5 * F * F / a;
  CHECK(e.impact_energy == Approx(0.5 * W * F * F));
  CHECK(e.depth == Approx(z_max).epsilon(1e-9));
  CHECK(e.body_KE == Approx(0.0).margin(1e-12));
  CHECK(e.gravity_work == Approx(W * (z_max + R)).epsilon(1e-9));
  CHECK(e.liquid_work == Approx(F0 * (z_max + R)).epsilon(1e-9));
  CHECK(std::abs(e.residual) < 1e-12);
  CHECK(e.liquid_work_model == Approx(fixed_angle_work(z_max, R, theta)));
  CHECK(e.liquid_KE_peak == Approx(0.1 * t_stop).epsilon(1e-9));  // rising column: its value at the deepest row
  CHECK(e.liquid_KE == Approx(0.1 * t_stop).epsilon(1e-9));
}

TEST_CASE("impact_energy: a force that does not move the body leaves a residual", "[impact_energy]") {
  // The body's motion as above, but the force reported on half of it: the balance misses by ~half.
  const double W = 0.36, F = 3.0, F0 = 2.0, R = 0.03, theta = 100.0 * std::numbers::pi / 180.0;
  Rows tr = constant_force_trajectory(W, F, F0, -R, 0.001, 1.0);
  for (auto& row : tr) row[kForce] *= 0.5;
  const ImpactEnergy e = impact_energy(tr, W, F, R, theta);
  CHECK(std::abs(e.residual) / e.impact_energy > 0.3);
  CHECK_THROWS_AS(impact_energy(Rows{}, W, F, R, theta), std::invalid_argument);
}
