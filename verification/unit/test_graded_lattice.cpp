// Graded lattice of a bath (scene drop.coarsen_*, setup.cpp make_drop_lattice): blocks of 2^k x 2^k
// cells away from the body's axis, each one particle of spacing 2^k dx.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "fvpm/scene.hpp"
#include "fvpm/setup.hpp"
#include "fvpm/simulation.hpp"
#include "test_runs.hpp"

using namespace fvpm;
using fvpm::test::impact_case_scene;
using fvpm::test::quiet_in_memory;

namespace {

// The vella_impact bath, 3 x 1 l_c at dx = 0.05 (60 x 20 cells), the body held above its surface
// at x = axis; graded by `levels` beyond `beyond` from the axis.
Scene graded_bath(int levels, double beyond, double axis) {
  Scene s = impact_case_scene();
  s.drop.L = 3.0;
  s.drop.height = 1.0;
  s.drop.L_over_dx = 60;
  s.walls.at(1).point_x = -1.5;
  s.walls.at(2).point_x = 1.5;
  s.body.radius = 0.2;
  s.body.centre_x = axis;
  s.body.centre_y = 1.5;
  s.body.density = 0.0;  // held: prescribed motion at rest
  s.body.velocity_y = 0.0;
  s.probe.body_watch = {};  // a held body has no float/sink outcome
  s.drop.coarsen_levels = levels;
  s.drop.coarsen_beyond = beyond;
  validate_scene(s);
  return s;
}

}  // namespace

TEST_CASE("graded lattice: blocks tile the bath, coarse only beyond their distance, flat top", "[graded]") {
  const double dx = 0.05, beyond = 0.3, axis = 0.1;
  const Scene s = graded_bath(2, beyond, axis);
  const ParticleState p = make_drop_lattice(s);
  const double rho = s.kernel.R_over_dx;
  double area = 0, top = -1e9;
  std::map<int, int> per_level;
  for (int i = 0; i < p.size(); ++i) {
    const double B = p.R[i] / (rho * dx);  // block size in cells
    const int k = static_cast<int>(std::lround(std::log2(B)));
    REQUIRE(B == Approx(double(1 << k)));
    ++per_level[k];
    area += B * B * dx * dx;
    if (k > 0) CHECK(std::abs(p.x[i] - axis) - 0.5 * B * dx >= beyond * (B / 2) - 1e-12);  // its near edge
    top = std::max(top, p.y[i] + p.R[i]);
  }
  CHECK(area == Approx(3.0 * 1.0).epsilon(1e-12));  // every cell in exactly one block
  CHECK(per_level[0] > 0);
  CHECK(per_level[1] > 0);
  CHECK(per_level[2] > 0);
  // The top of every top-layer support is the finest lattice's: a flat surface across the levels.
  const double fine_top = 1.0 - 0.5 * dx + rho * dx;
  CHECK(top == Approx(fine_top).epsilon(1e-12));
  for (int i = 0; i < p.size(); ++i)
    if (p.y[i] + p.R[i] > 1.0) CHECK(p.y[i] + p.R[i] == Approx(fine_top).epsilon(1e-12));
}

TEST_CASE("graded lattice: the supports cover the bath (free surface only on top)", "[graded]") {
  Scene s = graded_bath(2, 0.3, 0.1);
  s.run.max_steps = 1;
  s.run.t_end = 100.0;
  const RunResult r = run_simulation(s, quiet_in_memory());
  int exposed = 0;
  for (int i = 0; i < r.state.size(); ++i)
    if (r.geometry.free_surface[i]) {
      ++exposed;
      CHECK(r.state.y[i] + r.state.R[i] > 1.0);  // a hole inside the bath would expose an inner particle
    }
  CHECK(exposed > 0);
}

TEST_CASE("graded lattice: refused without a wall, a body, a rectangle or with jitter", "[graded][scene]") {
  Scene s = graded_bath(2, 0.3, 0.1);
  auto refused = [](Scene bad, const char* key) {
    try {
      validate_scene(bad);
    } catch (const std::exception& e) {
      return std::string(e.what()).find(key) != std::string::npos;
    }
    return false;
  };
  Scene no_body = s;
  no_body.body = Scene::Body{};
  CHECK(refused(no_body, "drop.coarsen_levels"));
  Scene jitter = s;
  jitter.drop.jitter = 0.1;
  CHECK(refused(jitter, "drop.coarsen_levels"));
  Scene no_distance = s;
  no_distance.drop.coarsen_beyond = 0.0;
  CHECK(refused(no_distance, "drop.coarsen_beyond"));
  Scene square = s;
  square.drop.shape = "square";
  CHECK(refused(square, "drop.coarsen_levels"));
}
