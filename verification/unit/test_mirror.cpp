// Symmetry line (mirror.hpp) and free-slip walls: a half scene with mirror ghosts reproduces the
// mirrored whole scene; a free-slip wall takes no tangential momentum.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "fvpm/integrator.hpp"
#include "fvpm/setup.hpp"
#include "fvpm/simulation.hpp"
#include "test_runs.hpp"

using namespace fvpm;
using fvpm::test::impact_case_scene;
using fvpm::test::quiet_in_memory;

namespace {

// A cylinder impact in a 2.5 x 1.25 bath (the vella_impact set-up, coarse): whole, or the half
// x > 0. dx = 1/8 and every lattice coordinate are exact binary fractions, so the two lattices are
// bit-identical mirror images (a last-bit difference would be amplified through the lattice's
// tangent circle pairs, whose lens area grows as the square root of the overlap).
Scene impact(bool half) {
  Scene s = impact_case_scene();
  s.drop.L = half ? 1.25 : 2.5;
  s.drop.centre_x = half ? 0.625 : 0.0;
  s.drop.height = 1.25;
  s.drop.L_over_dx = half ? 10 : 20;
  s.walls.at(2).point_x = 1.25;
  if (half) {
    s.walls.erase(s.walls.begin() + 1);  // the left wall: the mirror line takes its place
    s.symmetry.enabled = true;
  } else {
    s.walls.at(1).point_x = -1.25;
  }
  s.body.radius = 0.25;
  s.body.centre_y = 1.625;
  s.body.velocity_y = -3.0;
  s.fluid.c0 = 36.0;
  s.run.max_steps = 300;
  validate_scene(s);
  return s;
}

}  // namespace

TEST_CASE("symmetry line: the half scene with mirror ghosts follows the mirrored whole", "[mirror]") {
  const RunResult h = run_simulation(impact(true), quiet_in_memory());
  const RunResult w = run_simulation(impact(false), quiet_in_memory());
  REQUIRE(h.steps == 300);
  REQUIRE(w.steps == 300);
  REQUIRE(2 * h.state.size() == w.state.size());
  // Lattice order: column a of the half is column a + 10 of the whole.
  const int rows = h.state.size() / 10;
  double dmax = 0;
  for (int i = 0; i < h.state.size(); ++i) {
    const int k = i + 10 * rows;
    dmax = std::max({dmax, std::abs(h.state.x[i] - w.state.x[k]), std::abs(h.state.y[i] - w.state.y[k])});
  }
  // The body's bottom is more than half its radius below the surface (y = 1.25), the menisci
  // attached, and every particle and the body are where the whole scene has them, to round-off
  // (measured: 9e-16 m, body 4e-15 m/s).
  CHECK(w.state.body[1] - 0.25 < 1.25 - 0.125);
  CHECK(dmax < 1e-12);
  CHECK(std::abs(h.state.body[1] - w.state.body[1]) < 1e-12);
  CHECK(std::abs(h.state.body[3] - w.state.body[3]) < 1e-12);
}

TEST_CASE("symmetry line: a particle on the wrong side is refused, naming symmetry.x", "[mirror]") {
  Scene s = impact(true);
  s.symmetry.x = 0.3;  // the lattice starts at x = 0.05
  s.body.centre_x = 0.3;
  CHECK_THROWS_WITH(run_simulation(s, quiet_in_memory()), Catch::Contains("symmetry.x"));
}

TEST_CASE("free-slip wall: no shear, so a layer sliding along it keeps its momentum", "[mirror][walls]") {
  for (const WallKind kind : {WallKind::free_slip, WallKind::no_slip}) {
    Scene scene;
    scene.drop.L_over_dx = 8;
    scene.drop.on_wall = 0;
    scene.walls.push_back({});
    Solids solids;
    solids.walls.push_back(Wall{Vec2(0, 0), Vec2(0, 1), 90.0, Vec2(0, 0), kind});
    ParticleState s = make_drop_lattice(scene);
    initialise_at_rest(s, solids, 1.0);
    for (int i = 0; i < s.size(); ++i) s.px[i] = 0.1 * s.m[i];
    PhysicsConfig cfg;
    cfg.viscous.mu = 0.05;
    Physics ph(cfg, solids);
    Integrator integ(2);
    StageWork w;
    PhaseTimers t;
    double P0 = 0, P = 0;
    for (int i = 0; i < s.size(); ++i) P0 += s.px[i];
    for (int k = 0; k < 50; ++k) {
      integ.begin_step(s, ph, w, t);
      DtLimiter lim;
      integ.finish_step(s, ph.stable_dt(s, w, lim), ph, w, t);
    }
    for (int i = 0; i < s.size(); ++i) P += s.px[i];
    if (kind == WallKind::free_slip) CHECK(P == Approx(P0).epsilon(1e-12));
    else CHECK(P < 0.99 * P0);
  }
}

TEST_CASE("symmetry line: a particle that crosses it carries on as its mirror partner", "[mirror]") {
  // Two columns of three particles at x = -+0.02 m heading for each other at 4 m/s: their supports
  // (R = 0.125 m) pass through each other and the columns cross within the run. The whole pair
  // against the right column alone with mirror ghosts, folded after each step as run_simulation
  // does: the half's particles are the whole's on x > 0.
  auto pair = [](bool half) {
    ParticleState s;
    for (double x : half ? std::vector<double>{0.02} : std::vector<double>{-0.02, 0.02})
      for (int b = 0; b < 3; ++b) {
        s.x.push_back(x);
        s.y.push_back(0.1 * b);
      }
    const int n = s.size();
    s.R.assign(n, 0.125);
    s.m.assign(n, 0.0);
    s.px.assign(n, 0.0);
    s.py.assign(n, 0.0);
    s.V_evolved.assign(n, 0.0);
    const SymmetryLines line{half, 0.0};
    initialise_at_rest(s, Solids{}, 1.0, line);
    for (int i = 0; i < n; ++i) s.px[i] = (s.x[i] > 0 ? -4.0 : 4.0) * s.m[i];
    PhysicsConfig cfg;
    cfg.viscous.mu = 0.01;
    cfg.mirror = line;
    Physics ph(cfg, Solids{});
    Integrator integ(2);
    StageWork w;
    PhaseTimers t;
    for (int k = 0; k < 30; ++k) {
      integ.begin_step(s, ph, w, t);
      integ.finish_step(s, 1e-3, ph, w, t);
      if (half) fold_across_mirror(s, line);
    }
    std::vector<std::pair<double, double>> right;
    for (int i = 0; i < n; ++i)
      if (s.x[i] > 0) right.emplace_back(s.x[i], s.y[i]);
    std::sort(right.begin(), right.end(), [](const auto& p, const auto& q) { return p.second < q.second; });
    return std::make_pair(right, s.x[0]);
  };
  const auto [h, h_x0] = pair(true);
  const auto [w, w_x0] = pair(false);
  REQUIRE(h.size() == 3);
  REQUIRE(w.size() == 3);
  double dmax = 0;
  for (std::size_t k = 0; k < h.size(); ++k)
    dmax = std::max({dmax, std::abs(h[k].first - w[k].first), std::abs(h[k].second - w[k].second)});
  CHECK(dmax < 1e-12);
  // They did cross: the whole scene's particle 0 started at x = -0.02 and ends on x > 0; the half's
  // particle 0 was folded (it is the mirror partner).
  CHECK(w_x0 > 0.0);
  CHECK(h_x0 > 0.0);
}
