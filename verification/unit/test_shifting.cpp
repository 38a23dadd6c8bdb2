// Particle shifting (shifting.hpp): no push on a uniform lattice, in the interior or next to a
// wall (mirror images); a free-surface particle moves only along its surface; a sparse region
// draws its neighbours in; the wall-approach floor.
#include <catch2/catch.hpp>

#include <cmath>

#include "fvpm/geometry.hpp"
#include "fvpm/neighbours.hpp"
#include "fvpm/setup.hpp"
#include "fvpm/shifting.hpp"
#include "fvpm/walls.hpp"

using namespace fvpm;

namespace {

struct Cloud {
  ParticleState s;
  Solids solids;
  NeighbourList nbr;
  Geometry geo;
  std::vector<double> ux, uy;
  void prepare() {
    build_neighbours(s.x, s.y, s.R, nbr);
    compute_geometry(s.x, s.y, s.R, solids, nbr, geo);
    ux.assign(s.size(), 0.0);
    uy.assign(s.size(), 0.0);
  }
  void shift(double U) { add_shifting_velocity({s.x, s.y, s.R, nbr, geo, solids}, U, ux, uy); }
};

Cloud lattice_drop(int n, bool on_floor) {
  Scene sc;
  sc.drop.L_over_dx = n;
  Cloud c;
  if (on_floor) {
    sc.drop.on_wall = 0;
    sc.walls.emplace_back();
    c.solids.walls.push_back(Wall{});
  }
  c.s = make_drop_lattice(sc);
  c.prepare();
  return c;
}

}  // namespace

TEST_CASE("shifting: a uniform lattice is not pushed, in the interior or next to a wall", "[shifting]") {
  for (bool on_floor : {false, true}) {
    Cloud c = lattice_drop(12, on_floor);
    c.shift(1.0);
    const double dx = 1.0 / 12;
    for (int i = 0; i < c.s.size(); ++i) {
      // Farther from the free surface than the shifting kernel's support (2 R); on the floor the
      // rows next to the wall are included (the mirror images must balance them).
      const double to_side = 0.5 - std::abs(c.s.x[i]);
      const double to_top_or_bottom = on_floor ? 1.0 - c.s.y[i] : 0.5 - std::abs(c.s.y[i]);
      if (to_side < 2.5 * dx || to_top_or_bottom < 2.5 * dx) continue;
      CHECK(std::hypot(c.ux[i], c.uy[i]) < 1e-12);
    }
  }
}

TEST_CASE("shifting: a free-surface particle moves only along its surface", "[shifting]") {
  Cloud c = lattice_drop(10, true);
  c.shift(1.0);
  int checked = 0;
  for (int i = 0; i < c.s.size(); ++i) {
    if (!c.geo.free_surface[i]) continue;
    const Vec2 du(c.ux[i], c.uy[i]);
    CHECK(std::abs(du.dot(c.geo.E[i])) <= 1e-12 * c.geo.E[i].norm());
    ++checked;
  }
  CHECK(checked == 28);  // 10 on top, 9 on each side; the row on the wall has no exposed arc
}

TEST_CASE("shifting: a vacancy draws its neighbours in, and nothing moves toward the wall in the first row",
          "[shifting]") {
  Cloud c = lattice_drop(12, true);
  // Remove the particle nearest the point (0, 3.5 dx): an interior vacancy.
  const double dx = 1.0 / 12;
  int gone = 0;
  for (int i = 1; i < c.s.size(); ++i)
    if (std::hypot(c.s.x[i] - 0.5 * dx, c.s.y[i] - 3.5 * dx) < std::hypot(c.s.x[gone] - 0.5 * dx, c.s.y[gone] - 3.5 * dx))
      gone = i;
  const Vec2 hole(c.s.x[gone], c.s.y[gone]);
  ParticleState t;
  for (int i = 0; i < c.s.size(); ++i) {
    if (i == gone) continue;
    t.x.push_back(c.s.x[i]); t.y.push_back(c.s.y[i]); t.R.push_back(c.s.R[i]);
  }
  c.s.x = t.x; c.s.y = t.y; c.s.R = t.R;
  c.prepare();
  c.shift(1.0);
  int toward = 0;
  for (int i = 0; i < c.s.size(); ++i) {
    const Vec2 d = hole - Vec2(c.s.x[i], c.s.y[i]);
    if (d.norm() < 1.01 * dx) toward += Vec2(c.ux[i], c.uy[i]).dot(d) > 0.0;  // the 4 nearest
    if (c.s.y[i] < 0.5 * c.s.R[i]) CHECK(c.uy[i] >= 0.0);
  }
  CHECK(toward == 4);
}

TEST_CASE("walls: with a floor, the approach correction stops a centre at the floor", "[walls][shifting]") {
  const Vec2 N(0, 1), ub(0, 0), u(0.3, -0.8);
  // Above the floor: the approach speed is scaled by (s - floor) / (layer - floor).
  const Vec2 d = wall_approach_correction(u, ub, N, 0.5, 1.0, 0.25);
  CHECK((u + d).dot(N) == Approx(u.dot(N) / 3.0).epsilon(1e-14));
  // At or below it: no approach at all; tangential motion untouched.
  for (double s : {0.25, 0.1}) {
    const Vec2 d0 = wall_approach_correction(u, ub, N, s, 1.0, 0.25);
    CHECK((u + d0).dot(N) == Approx(0.0).margin(1e-15));
    CHECK((u + d0).x() == u.x());
  }
  // floor = 0 is the scale s / layer exactly.
  CHECK(wall_approach_correction(u, ub, N, 0.25, 1.0, 0.0) == wall_approach_correction(u, ub, N, 0.25, 1.0));
}
