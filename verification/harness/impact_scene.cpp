#include "harness/impact_scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fvpm::verify {

namespace {

// The bath: width, depth and side walls; with a symmetry line, the half x > 0 only.
void lay_bath(Scene& s, const Impact& c, double dx) {
  s.drop.L = c.width;
  s.drop.L_over_dx = static_cast<int>(std::lround(c.width / dx));
  s.drop.height = c.depth;
  s.walls.at(1).point_x = -0.5 * c.width;
  s.walls.at(2).point_x = 0.5 * c.width;
  if (c.free_slip_side_walls) s.walls.at(1).kind = s.walls.at(2).kind = "free_slip";
  if (!c.symmetry) return;
  // A mirror line through the axis, the lattice from x = 0 at exactly dx (a whole number of
  // columns; the half-width rounds to it), the side wall at its edge.
  const int columns = static_cast<int>(std::lround(0.5 * c.width / dx));
  s.drop.L = columns * dx;
  s.drop.L_over_dx = columns;
  s.drop.centre_x = 0.5 * s.drop.L;
  s.walls.at(2).point_x = s.drop.L;
  s.walls.erase(s.walls.begin() + 1);  // the left wall
  s.symmetry.enabled = true;
  s.symmetry.x = 0.0;
}

// The impact: the body above the surface at speed F, the liquid's viscosity from Re, the output.
void set_impact(Scene& s, const Impact& c, double dx) {
  const double r = c.R;
  s.body.radius = r;
  s.body.centre_y = c.depth + dx + r;  // bottom one dx above the lattice top: clear of every centre
  s.body.velocity_y = -c.F;
  s.body.density = c.W / (std::numbers::pi * r * r);
  s.body.theta_e = c.theta_deg;
  // The deepest fixed-angle meniscus.
  s.probe.body_watch.sink_depth = 2.0 * std::sin(0.5 * c.theta_deg * std::numbers::pi / 180.0);
  s.fluid.mu = s.fluid.rho0 * c.F_ref * 2.0 * r / c.Re;
  s.fluid.c0 = 12.0 * std::max(c.F, 3.0);  // impact Mach number <= 1/12
  s.run.t_end = c.t_end;
  s.run.threads = 1;  // two runs at a time on two cores: OpenMP threads on top would oversubscribe
  s.output.snapshots = c.snapshots;
  s.output.snapshot_format = "csv";
  // A history row every 20 steps at 2r/dx <= 8, and at the same interval in time when finer (the
  // step falls with dx). Output only: the classifier watches every step.
  s.output.history_every = 20 * std::max(1, c.two_r_over_dx / 8);
}

// The variants: a prescribed push, a release from rest, graded particles, the bath alone.
void set_variant(Scene& s, const Impact& c) {
  if (c.push_speed > 0) {
    s.body.density = 0.0;  // prescribed motion
    s.body.velocity_y = -c.push_speed;
    s.probe.body_watch = {};  // no float/sink classifier: the force is the result
    if (!c.push_at_impact_mu) s.fluid.mu = impact_push_mu;
    s.fluid.c0 = 12.0;  // flow speeds stay below 1 sqrt(g l_c): Mach <= 1/12
  }
  if (c.static_release) {
    s.body.velocity_y = 0.0;
    s.fluid.mu = impact_release_mu;
    s.fluid.c0 = 12.0;  // the body settles at < 0.6 sqrt(g l_c): Mach <= 1/20
  }
  if (c.body && c.coarsen_levels > 0) {  // laid out from the body's axis
    s.drop.coarsen_levels = c.coarsen_levels;
    s.drop.coarsen_beyond = c.coarsen_beyond_r * c.R;
  }
  if (!c.body) {
    s.body = Scene::Body{};
    s.probe.body_watch = {};
    s.fluid.c0 = 20.0;  // 10 x the largest gravity-wave speed sqrt(g depth) of the bath
  }
}

}  // namespace

Scene impact_scene(const Impact& c) {
  Scene s = load_scene(FVPM_SOURCE_DIR "/verification/cases/vella_impact/vella_impact.toml");
  const double dx = 2.0 * c.R / c.two_r_over_dx;
  lay_bath(s, c, dx);
  set_impact(s, c, dx);
  set_variant(s, c);
  if (c.cfl > 0) s.run.cfl = c.cfl;
  validate_scene(s);
  return s;
}

}  // namespace fvpm::verify
