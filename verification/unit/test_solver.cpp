// Flow solver: determinism across threads and neighbour skins, conservation, cohesion direction.
#include <catch2/catch.hpp>
#include <omp.h>

#include <cmath>

#include "fvpm/integrator.hpp"
#include "fvpm/parallel.hpp"
#include "fvpm/setup.hpp"
#include "fvpm/surface_tension.hpp"

using namespace fvpm;

namespace {

struct SmallRun {
  ParticleState s;
  long neighbour_builds = 0;
};

// A viscous square drop of n x n particles, jittered, advanced by `steps` steps.
SmallRun advance(int threads, double skin_over_R, int steps, int rk_stages = 2, int n = 8) {
  omp_set_num_threads(threads);
  Scene scene;
  scene.drop.L_over_dx = n;
  scene.drop.jitter = 0.1;
  scene.kernel.R_over_dx = 1.2;
  PhysicsConfig cfg;
  cfg.viscous.mu = 0.02;
  cfg.surface_tension.sigma = 1.0;
  cfg.skin_over_R = skin_over_R;
  Physics ph(cfg, Solids{});
  SmallRun run{make_drop_lattice(scene)};
  initialise_at_rest(run.s, Solids{}, 1.0);
  Integrator integ(rk_stages);
  StageWork w;
  PhaseTimers t;
  for (int k = 0; k < steps; ++k) {
    integ.begin_step(run.s, ph, w, t);
    DtLimiter lim;
    integ.finish_step(run.s, ph.stable_dt(run.s, w, lim), ph, w, t);
  }
  run.neighbour_builds = w.neighbour_builds;
  omp_set_num_threads(2);
  return run;
}

void require_identical(const ParticleState& a, const ParticleState& b) {
  REQUIRE(a.size() == b.size());
  for (int i = 0; i < a.size(); ++i) {
    REQUIRE(a.x[i] == b.x[i]);
    REQUIRE(a.y[i] == b.y[i]);
    REQUIRE(a.m[i] == b.m[i]);
    REQUIRE(a.px[i] == b.px[i]);
    REQUIRE(a.py[i] == b.py[i]);
  }
}

}  // namespace

TEST_CASE("one and two threads give bit-identical runs", "[solver][determinism]") {
  // Large enough that the loops really run threaded (parallel_min_particles).
  const int n = 48;
  static_assert(48 * 48 >= parallel_min_particles);
  const SmallRun one = advance(1, 0.2, 20, 2, n), two = advance(2, 0.2, 20, 2, n);
  require_identical(one.s, two.s);
}

TEST_CASE("the Verlet skin changes the cost, not the numbers", "[solver][determinism]") {
  const SmallRun no_skin = advance(2, 0.0, 60), skin = advance(2, 0.3, 60);
  REQUIRE(skin.neighbour_builds < no_skin.neighbour_builds);
  require_identical(no_skin.s, skin.s);
}

TEST_CASE("mass, momentum and angular momentum of a free drop are conserved to round-off", "[solver][conservation]") {
  for (int stages : {2, 3}) {
    const SmallRun r0 = advance(2, 0.2, 0, stages), r = advance(2, 0.2, 200, stages);
    double m0 = 0, m = 0, px = 0, py = 0, lz = 0, speed = 0;
    for (int i = 0; i < r.s.size(); ++i) {
      m0 += r0.s.m[i];
      m += r.s.m[i];
      px += r.s.px[i];
      py += r.s.py[i];
      lz += r.s.x[i] * r.s.py[i] - r.s.y[i] * r.s.px[i];
      speed = std::max(speed, std::hypot(r.s.px[i], r.s.py[i]) / r.s.m[i]);
    }
    REQUIRE(speed > 1e-3);  // the drop is really moving
    INFO("mass change " << std::abs(m - m0) / m0 << ", momentum " << std::hypot(px, py) / m0);
    CHECK(std::abs(m - m0) / m0 < 1e-13);
    CHECK(std::hypot(px, py) / m0 < 1e-15);
    // Angular momentum too, although beta_ij of this irregular cloud is not along x_j - x_i: the
    // internal torque is removed per region and the step balance closes (angular_momentum.hpp).
    INFO("angular momentum " << std::abs(lz) / m0);
    CHECK(std::abs(lz) / m0 < 1e-14);
  }
}

TEST_CASE("cohesion acts along the centre line for equal radii", "[surface_tension]") {
  const Vec2 d = cohesion_direction(Vec2(0, 0), 1.0, Vec2(1, 1), 1.0, Vec2(0.2, 1.3));
  CHECK(d.x() == Approx(std::sqrt(0.5)).epsilon(1e-15));
  CHECK(d.y() == Approx(std::sqrt(0.5)).epsilon(1e-15));
}

TEST_CASE("cohesion follows the external common tangent for unequal radii", "[surface_tension]") {
  const Vec2 xi(0, 0), xj(1.5, 0.2);
  const double Ri = 1.0, Rj = 0.6;
  const Vec2 P(0.7, 0.9);  // above the centre line
  const Vec2 t = cohesion_direction(xi, Ri, xj, Rj, P);
  CHECK(t.norm() == Approx(1.0).epsilon(1e-14));
  // A line with direction t at distance R_i from x_i and R_j from x_j, both on P's side.
  const Vec2 nrm(-t.y(), t.x());
  const double ci = nrm.dot(xi), cj = nrm.dot(xj);
  CHECK(std::abs((ci + Ri) - (cj + Rj)) < 1e-14);  // tangent to both circles, same side
  CHECK(t.dot(xj - xi) > 0.0);                      // pulls i toward j
  // Swapping the particles reverses the force exactly.
  const Vec2 back = cohesion_direction(xj, Rj, xi, Ri, P);
  CHECK((back + t).norm() < 1e-15);
}
