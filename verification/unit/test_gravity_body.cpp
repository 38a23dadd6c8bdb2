// Gravity about the hydrostatic state (hydrostatic.hpp), the rigid disc's force, and the
// float/sink classifier (body_watch.hpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "fvpm/body_watch.hpp"
#include "fvpm/hydrostatic.hpp"
#include "fvpm/physics.hpp"
#include "fvpm/setup.hpp"
#include "fvpm/simulation.hpp"
#include "test_runs.hpp"

using namespace fvpm;
using fvpm::test::impact_case_scene;
using fvpm::test::quiet_in_memory;

namespace {

constexpr double pi = std::numbers::pi;

Scene bath_scene(double width, double height, int n_across) {
  Scene s = impact_case_scene();
  s.drop.L = width;
  s.drop.height = height;
  s.drop.L_over_dx = n_across;
  s.walls.at(1).point_x = -0.5 * width;
  s.walls.at(2).point_x = 0.5 * width;
  s.body = Scene::Body{};
  s.probe.body_watch = {};
  s.fluid.c0 = 20.0;
  validate_scene(s);
  return s;
}

}  // namespace

TEST_CASE("hydrostatic: the Tait reference satisfies dp/dz = rho g and p = 0 at the datum", "[gravity]") {
  const TaitEOS eos{1000.0, 15.0, 7.0};
  const Hydrostatic h(eos, Vec2(0.0, -9.81), -2.0);  // datum: g_hat . x = -2, i.e. y = 2
  CHECK(h.pressure(Vec2(0.3, 2.0)) == Approx(0.0).margin(1e-9));
  for (double y : {0.1, 1.0, 1.9}) {
    const double e = 1e-4;
    const double dpdz = (h.pressure(Vec2(0, y - e)) - h.pressure(Vec2(0, y + e))) / (2 * e);
    CHECK(dpdz == Approx(h.density(Vec2(0, y)) * 9.81).epsilon(1e-8));
    CHECK(eos.pressure(h.density(Vec2(0, y))) == Approx(h.pressure(Vec2(0, y))).epsilon(1e-12));
  }
  SECTION("gamma = 1 is the exponential limit") {
    const Hydrostatic h1(TaitEOS{1.0, 3.0, 1.0}, Vec2(0, -1), 0.0);
    const double z = 0.7;  // depth below y = 0
    CHECK(h1.pressure(Vec2(0, -z)) == Approx(9.0 * std::expm1(z / 9.0)).epsilon(1e-14));
  }
}

TEST_CASE("hydrostatic: p_h on a whole circle is int grad p_h dV = rho_h g pi R^2", "[gravity]") {
  // Divergence theorem, exact for the linearised p_h: an isolated particle then gets
  // (m - rho_h V) g + rho_h V g = m g, free fall. Opposite half-arcs sum to it.
  const TaitEOS eos{1.0, 20.0, 7.0};
  const Hydrostatic h(eos, Vec2(0, -1), -1.0);
  const Vec2 c(0.2, 0.5);
  const double R = 0.1;
  const Vec2 full = h.arc_force(c, R, 0.0, 2.0 * pi);
  CHECK(full.x() == Approx(0.0).margin(1e-15));
  CHECK(full.y() == Approx(h.density(c) * pi * R * R * -1.0).epsilon(1e-12));
  const Vec2 halves = h.arc_force(c, R, 0.3, 0.3 + pi) + h.arc_force(c, R, 0.3 + pi, 0.3 + 2.0 * pi);
  CHECK(halves.x() == Approx(full.x()).margin(1e-15));
  CHECK(halves.y() == Approx(full.y()).epsilon(1e-12));
}

TEST_CASE("gravity: a lattice bath between walls starts and stays in discrete equilibrium", "[gravity]") {
  // The well-balanced split with the balanced datum: 200 steps of a 20 x 10 bath keep every
  // speed at round-off (the plain scheme moves the top layer at ~1e-3 sqrt(g l) at once).
  Scene s = bath_scene(2.0, 1.0, 20);
  s.run.max_steps = 200;
  s.run.t_end = 100.0;
  const RunResult r = run_simulation(s, quiet_in_memory());
  double vmax = 0;
  for (const HistoryRow& h : r.history) vmax = std::max(vmax, h.d.max_speed);
  CHECK(vmax < 1e-12);
  CHECK(r.steps == 200);
}

TEST_CASE("body: a fixed disc under a bath feels its buoyancy", "[gravity]") {
  Scene s = bath_scene(2.0, 1.2, 20);
  s.body.radius = 0.2;
  s.body.centre_y = 0.6;
  s.body.density = 0.0;  // prescribed: held at rest
  s.fluid.mu = 0.3;      // damp the acoustic ringing of the start
  s.run.t_end = 0.6;
  s.output.history_every = 5;
  validate_scene(s);
  const RunResult r = run_simulation(s, quiet_in_memory());
  // Average over the second half: the start rings acoustically around the hydrostatic value.
  double sum = 0;
  int k = 0;
  for (const HistoryRow& h : r.history)
    if (h.t > 0.3) { sum += h.body_force.y(); ++k; }
  REQUIRE(k > 0);
  CHECK(sum / k == Approx(pi * 0.2 * 0.2).epsilon(0.05));  // rho |g| pi r^2
}

TEST_CASE("body_watch: the float and sink criteria", "[gravity]") {
  const Vec2 g(0, -1);
  SECTION("passing the sink depth sinks") {
    BodyWatch w(g, -2.0, 0.2, 1.5);  // surface at y = 2
    CHECK(w.observe({0.0, Vec2(0, 2.3), Vec2(0, -3), 0}) == Outcome::open);
    CHECK(w.observe({0.1, Vec2(0, 1.0), Vec2(0, -2), 2}) == Outcome::open);
    CHECK(w.observe({0.2, Vec2(0, 0.29), Vec2(0, -1), 2}) == Outcome::sinks);  // top 1.51 below
  }
  SECTION("menisci closing over a submerged body sinks") {
    BodyWatch w(g, -2.0, 0.2, 1.5);
    CHECK(w.observe({0.1, Vec2(0, 1.9), Vec2(0, -1), 2}) == Outcome::open);  // top above the surface
    CHECK(w.observe({0.2, Vec2(0, 1.7), Vec2(0, -1), 0}) == Outcome::sinks);  // top 0.1 below, dry
  }
  SECTION("a rebound of 0.1 r with menisci attached floats; a smaller one does not") {
    BodyWatch w(g, -2.0, 0.2, 1.5);
    CHECK(w.observe({0.1, Vec2(0, 1.5), Vec2(0, -1), 2}) == Outcome::open);
    CHECK(w.observe({0.2, Vec2(0, 1.51), Vec2(0, 0.1), 2}) == Outcome::open);
    CHECK(w.observe({0.3, Vec2(0, 1.521), Vec2(0, 0.1), 2}) == Outcome::floats);
    CHECK(w.t_decided() == 0.3);
    CHECK(w.observe({0.4, Vec2(0, 0.0), Vec2(0, -5), 0}) == Outcome::floats);  // decided stays
  }
  SECTION("held at the end of the run floats") {
    BodyWatch w(g, -2.0, 0.2, 1.5);
    CHECK(w.observe({0.1, Vec2(0, 1.8), Vec2(0, 0), 2}) == Outcome::open);
    CHECK(w.finish({4.0, Vec2(0, 1.8), Vec2(0, 0), 2}) == Outcome::floats);
  }
}
