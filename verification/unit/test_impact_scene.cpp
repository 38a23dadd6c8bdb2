// The cylinder-impact scene (verification/harness/impact_scene.hpp) in its three body modes: an
// impact from F, the slow push (prescribed motion) and the static release (at rest, viscous).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "harness/impact_scene.hpp"

using namespace fvpm;
using namespace fvpm::verify;

TEST_CASE("impact scene: speed, viscosity and sound speed follow the mode", "[impact_scene]") {
  Impact c;
  c.W = 2.0;
  c.F = 5.0;
  const Scene impact = impact_scene(c);
  CHECK(impact.body.velocity_y == Approx(-5.0));
  CHECK(impact.fluid.mu == Approx(c.F_ref * 2.0 * c.R / c.Re));
  CHECK(impact.fluid.c0 == Approx(60.0));
  CHECK(impact.body.density == Approx(2.0 / (std::numbers::pi * c.R * c.R)));

  Impact release = c;
  release.static_release = true;
  const Scene rest = impact_scene(release);
  CHECK(rest.body.velocity_y == 0.0);  // F is ignored: placed at rest
  CHECK(rest.fluid.mu == impact_release_mu);
  CHECK(rest.fluid.c0 == Approx(12.0));
  CHECK(rest.body.density == impact.body.density);  // the weight is W's: it falls freely
  CHECK(rest.probe.body_watch == impact.probe.body_watch);  // the impact's classifier decides

  Impact push = c;
  push.push_speed = 0.1;
  const Scene pushed = impact_scene(push);
  CHECK(pushed.body.density == 0.0);  // prescribed motion
  CHECK(pushed.body.velocity_y == Approx(-0.1));
  CHECK(pushed.fluid.mu == impact_push_mu);
}

TEST_CASE("impact scene: a graded bath is laid out from the body's radius, the bath alone stays uniform",
          "[impact_scene]") {
  Impact c;
  c.R = 0.05;
  c.coarsen_levels = 3;
  const Scene graded = impact_scene(c);
  CHECK(graded.drop.coarsen_levels == 3);
  CHECK(graded.drop.coarsen_beyond == Approx(3.0 * 0.05));  // 3 r by default
  CHECK(impact_scene(Impact{}).drop.coarsen_levels == 0);    // uniform unless asked

  Impact bath = c;
  bath.body = false;
  CHECK(impact_scene(bath).drop.coarsen_levels == 0);  // no axis to grade from
}
