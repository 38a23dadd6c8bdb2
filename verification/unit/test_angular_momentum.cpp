// Angular momentum (angular_momentum.hpp, docs/method.md 2.6): the rigid-rotation removal of the
// internal torque, the step balance, and what they must leave alone (walls, the symmetry line).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include <omp.h>

#include "fvpm/angular_momentum.hpp"
#include "fvpm/integrator.hpp"
#include "fvpm/setup.hpp"

using namespace fvpm;

namespace {

double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

// A jittered L_over_dx^2 drop of side L centred at (cx, 0), at rest, m = rho0 V_i.
ParticleState jittered_drop(int L_over_dx, double L, double cx, unsigned seed, const SymmetryLines& line = {}) {
  Scene sc;
  sc.drop.L_over_dx = L_over_dx;
  sc.drop.L = L;
  sc.drop.centre_x = cx;
  sc.drop.jitter = 0.2;
  sc.drop.seed = seed;
  ParticleState s = make_drop_lattice(sc);
  initialise_at_rest(s, Solids{}, 1.0, line);
  return s;
}

// The laplace case's fluid (rho0 = sigma = 1, c0 = 10), Oh = 0.0166 on L = 1.
PhysicsConfig capillary_fluid() {
  PhysicsConfig cfg;
  cfg.viscous.mu = 0.0166;
  cfg.surface_tension.sigma = 1.0;
  return cfg;
}

// Angular momentum about the origin. About a fixed point, not the centre of mass: the
// interparticle mass fluxes move the centre of mass sum m_i x_i / M at a speed other than P / M.
double angular_momentum(const ParticleState& s) {
  double L = 0;
  for (int i = 0; i < s.size(); ++i) L += cross(s.x[i], s.y[i], s.px[i], s.py[i]);
  return L;
}

// a followed by particles [from, to) of b.
ParticleState joined(const ParticleState& a, const ParticleState& b, int from, int to) {
  ParticleState s = a;
  s.resize(a.size() + to - from);
  for (int k = from; k < to; ++k) s.copy_particle(a.size() + k - from, b, k);
  s.body = a.body;
  return s;
}

double total_mass(const ParticleState& s) {
  double M = 0;
  for (double m : s.m) M += m;
  return M;
}

void run_steps(ParticleState& s, const Physics& ph, int rk_stages, int steps, bool fold = false) {
  Integrator integ(rk_stages);
  StageWork w;
  PhaseTimers t;
  for (int k = 0; k < steps; ++k) {
    integ.begin_step(s, ph, w, t);
    DtLimiter lim;
    integ.finish_step(s, ph.stable_dt(s, w, lim), ph, w, t);
    if (fold) fold_across_mirror(s, ph.config().mirror);
  }
}

// The regions by breadth-first search over the overlapping pairs, numbered by their lowest index:
// the definition find_regions must meet.
std::vector<int> regions_by_search(const std::vector<double>& x, const std::vector<double>& y,
                                   const std::vector<double>& R, const NeighbourList& nbr) {
  const int n = nbr.size();
  std::vector<int> label(n, -1), queue;
  int count = 0;
  for (int seed = 0; seed < n; ++seed) {
    if (label[seed] >= 0) continue;
    label[seed] = count;
    queue.assign(1, seed);
    for (std::size_t k = 0; k < queue.size(); ++k)
      for (int q = nbr.offset[queue[k]]; q < nbr.offset[queue[k] + 1]; ++q) {
        const int i = queue[k], j = nbr.index[q];
        if (label[j] < 0 && supports_overlap(x[j] - x[i], y[j] - y[i], R[i], R[j])) {
          label[j] = count;
          queue.push_back(j);
        }
      }
    ++count;
  }
  return label;
}

}  // namespace

TEST_CASE("angular momentum: the regions are the overlap graph's components on any thread count", "[angular_momentum]") {
  // 6,000 particles scattered so sparsely that they form hundreds of regions, chains and lone
  // particles among them, in random index order: the concurrent links meet in every order. The
  // last 500 stand for mirror ghosts.
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const int n = 6000, n_real = 5500;
  std::vector<double> x(n), y(n), R(n);
  for (int i = 0; i < n; ++i) {
    x[i] = 40.0 * U(gen);
    y[i] = 40.0 * U(gen);
    R[i] = 0.2 + 0.1 * U(gen);
  }
  NeighbourList nbr;
  build_neighbours(x, y, R, nbr, 0.05);
  const std::vector<int> expected = regions_by_search(x, y, R, nbr);
  const int count = *std::max_element(expected.begin(), expected.end()) + 1;
  REQUIRE(count > 200);
  REQUIRE(count < n / 2);  // many regions of more than one particle
  const int saved = omp_get_max_threads();
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    Regions g;
    find_regions(x, y, R, nbr, n_real, g);
    CHECK(g.count == count);
    CHECK(g.label == expected);
    std::vector<char> closed(count, 1);
    for (int i = n_real; i < n; ++i) closed[expected[i]] = 0;
    CHECK(g.closed == closed);
  }
  omp_set_num_threads(saved);
}

TEST_CASE("angular momentum: the removal is a rigid rotation per region with torque exactly -T", "[angular_momentum]") {
  // Two jittered clusters far apart, one lone particle, and one cluster with a ghost at its end
  // (n_real excludes it): random internal forces on all of them.
  ParticleState a = jittered_drop(6, 0.6, 0.0, 1), b = jittered_drop(5, 0.5, 3.0, 2);
  std::vector<double> x = a.x, y = a.y, R = a.R, m = a.m;
  x.insert(x.end(), b.x.begin(), b.x.end());
  y.insert(y.end(), b.y.begin(), b.y.end());
  R.insert(R.end(), b.R.begin(), b.R.end());
  m.insert(m.end(), b.m.begin(), b.m.end());
  for (double v : {10.0, 20.0}) {  // a lone particle, then the real end of the last cluster
    x.push_back(v);
    y.push_back(0.0);
    R.push_back(0.1);
    m.push_back(0.01);
  }
  x.push_back(20.15);  // its ghost: overlaps particle n - 2
  y.push_back(0.0);
  R.push_back(0.1);
  m.push_back(0.01);
  const int n = static_cast<int>(x.size());
  NeighbourList nbr;
  build_neighbours(x, y, R, nbr, 0.02);
  Regions g;
  find_regions(x, y, R, nbr, n - 1, g);
  REQUIRE(g.count == 4);
  CHECK(g.label[0] == 0);
  CHECK(g.label[a.size()] == 1);
  CHECK(g.closed == std::vector<char>{1, 1, 1, 0});

  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<double> fx(n), fy(n);
  for (int i = 0; i < n; ++i) {
    fx[i] = U(gen);
    fy[i] = U(gen);
  }
  std::vector<double> px(n, 0.0), py(n, 0.0);
  RegionMoments mom;
  remove_internal_torque(g, x, y, m, fx, fy, nullptr, px, py, mom);
  for (int c = 0; c < 2; ++c) {
    double Fx = 0, Fy = 0, T = 0, dT = 0, scale = 0;
    for (int i = 0; i < n; ++i) {
      if (g.label[i] != c) continue;
      const double rx = x[i] - mom.xc[c], ry = y[i] - mom.yc[c];
      Fx += px[i];
      Fy += py[i];
      T += cross(rx, ry, fx[i], fy[i]);
      dT += cross(rx, ry, px[i], py[i]);
      scale += std::hypot(rx, ry) * std::hypot(fx[i], fy[i]);
    }
    REQUIRE(std::abs(T) > 1e-3 * scale);  // a real torque to remove
    CHECK(std::abs(Fx) + std::abs(Fy) <= 1e-15 * scale);
    CHECK(std::abs(dT + T) <= 1e-15 * scale);
    // No strain: the added accelerations are alpha z x (x_i - x_c), the same alpha for every pair.
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (g.label[i] == c && g.label[j] == c) {
          const double dax = px[j] / m[j] - px[i] / m[i], day = py[j] / m[j] - py[i] / m[i];
          CHECK(std::abs(dax * (x[j] - x[i]) + day * (y[j] - y[i])) <=
                1e-14 * std::hypot(dax, day) * std::hypot(x[j] - x[i], y[j] - y[i]));
        }
  }
  // The lone particle and the region with a ghost are left alone.
  for (int i = n - 3; i < n; ++i) {
    CHECK(px[i] == 0.0);
    CHECK(py[i] == 0.0);
  }
}

TEST_CASE("angular momentum: a jittered drop stays at rest in rotation to round-off, RK2 and RK3", "[angular_momentum]") {
  for (int stages : {2, 3}) {
    ParticleState s = jittered_drop(10, 1.0, 0.0, 1);
    const Physics ph(capillary_fluid(), Solids{});
    run_steps(s, ph, stages, 400);
    // M U L with U = sqrt(sigma / (rho0 L)) = 1 m/s, L = 1 m. Without the stage removal this
    // start reaches 1.5e-4 M U L by step 400 (the first transient of the irregular cloud), and
    // without the step balance 3e-8 (measured).
    CAPTURE(stages);
    CHECK(std::abs(angular_momentum(s)) <= 1e-14 * total_mass(s));
  }
}

TEST_CASE("angular momentum: a rigidly turning drop keeps its angular momentum to round-off", "[angular_momentum]") {
  ParticleState s = jittered_drop(10, 1.0, 0.0, 2);
  const double omega = 0.2;  // [1/s]: an edge speed of 0.1 U, about the origin (P != 0)
  for (int i = 0; i < s.size(); ++i) {
    s.px[i] = -omega * (s.y[i] + 0.01) * s.m[i];
    s.py[i] = omega * s.x[i] * s.m[i];
  }
  const double L0 = angular_momentum(s);
  const Physics ph(capillary_fluid(), Solids{});
  run_steps(s, ph, 2, 400);
  CHECK(std::abs(angular_momentum(s) - L0) <= 1e-13 * std::abs(L0));
}

TEST_CASE("angular momentum: a drop on a wall is left alone, a free drop beside it is not", "[angular_momentum][walls]") {
  // A jittered drop on a no-slip wall, sliding and turning so that the wall's shear has a torque,
  // and a jittered free drop above it, out of reach. The wall's region must keep every torque of
  // its terms (a rigid rotation is not a motion the wall allows); the free region must lose its
  // internal one.
  Scene sc;
  sc.drop.L_over_dx = 8;
  sc.drop.on_wall = 0;
  sc.drop.jitter = 0.2;
  sc.walls.emplace_back();
  sc.walls[0].theta_e = 70.0;
  Solids solids;
  solids.walls.push_back(Wall{Vec2(0, 0), Vec2(0, 1), 70.0, Vec2(0, 0), WallKind::no_slip});
  ParticleState on_wall = make_drop_lattice(sc);
  const int n_wall = on_wall.size();
  ParticleState free_drop = jittered_drop(6, 0.6, 0.0, 7);
  for (double& y : free_drop.y) y += 3.0;
  ParticleState s = joined(on_wall, free_drop, 0, free_drop.size());
  initialise_at_rest(s, solids, 1.0);
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int i = 0; i < n_wall; ++i) {
    s.px[i] = (0.3 - 0.5 * s.y[i] + 0.05 * U(gen)) * s.m[i];
    s.py[i] = (-0.2 + 0.5 * s.x[i] + 0.05 * U(gen)) * s.m[i];
  }
  for (int i = n_wall; i < s.size(); ++i) {  // a random flow, so that the viscous traction has a torque
    s.px[i] = 0.05 * U(gen) * s.m[i];
    s.py[i] = 0.05 * U(gen) * s.m[i];
  }
  const Physics ph(capillary_fluid(), solids);
  StageWork w;
  PhaseTimers t;
  Rates r;
  ph.prepare(s, w, t);
  ph.rates(s, w, r, t);
  REQUIRE(w.angular_momentum.regions.count == 2);
  const int c_wall = w.angular_momentum.regions.label[0], c_free = w.angular_momentum.regions.label[n_wall];
  REQUIRE(c_wall != c_free);
  CHECK(!w.angular_momentum.regions.closed[c_wall]);
  CHECK(w.angular_momentum.region_moments.alpha[c_wall] == 0.0);
  REQUIRE(w.angular_momentum.regions.closed[c_free]);
  REQUIRE(w.angular_momentum.region_moments.alpha[c_free] != 0.0);  // the jittered free drop had an internal torque
  // dL/dt of the free region's rates about its centre: zero to round-off (no external term).
  double M = 0, mx = 0, my = 0;
  for (int i = n_wall; i < s.size(); ++i) {
    M += s.m[i];
    mx += s.m[i] * s.x[i];
    my += s.m[i] * s.y[i];
  }
  const double xc = mx / M, yc = my / M;
  double T = 0, scale = 0;
  for (int i = n_wall; i < s.size(); ++i) {
    T += cross(s.x[i] - xc, s.y[i] - yc, r.px[i], r.py[i]) + cross(r.x[i], r.y[i], s.px[i], s.py[i]);
    scale += std::hypot(s.x[i] - xc, s.y[i] - yc) * std::hypot(r.px[i], r.py[i]);
  }
  CHECK(std::abs(T) <= 1e-14 * scale);
  CHECK(std::abs(w.angular_momentum.region_moments.T[c_free]) > 1e-10 * scale);  // what was removed was not round-off
}

TEST_CASE("angular momentum: a half scene on a symmetry line gives the whole scene's motion", "[angular_momentum][mirror]") {
  // The half: a jittered drop across the line x = 0 (the whole of it is its mirror completion)
  // and one away from it (the whole has its mirror twin, turning the other way). The ghosts'
  // forces on the half are external to it: the region across the line must not be projected on
  // its own, while the one away from it must, as in the whole scene.
  const SymmetryLines line{true, 0.0};
  ParticleState across = jittered_drop(5, 0.5, 0.25, 3), away = jittered_drop(6, 0.6, 1.2, 4);
  ParticleState half = joined(across, away, 0, away.size());
  ParticleState whole = joined(half, half, 0, half.size());
  for (int i = 0; i < half.size(); ++i) whole.x[half.size() + i] = -half.x[i];
  initialise_at_rest(half, Solids{}, 1.0, line);
  initialise_at_rest(whole, Solids{}, 1.0);
  PhysicsConfig cfg = capillary_fluid();
  const Physics ph_whole(cfg, Solids{});
  cfg.mirror = line;
  const Physics ph_half(cfg, Solids{});
  run_steps(half, ph_half, 2, 300, true);
  run_steps(whole, ph_whole, 2, 300);
  double dmax = 0, L_away = 0, M_away = 0;
  for (int i = 0; i < half.size(); ++i)
    dmax = std::max({dmax, std::abs(half.x[i] - whole.x[i]), std::abs(half.y[i] - whole.y[i]),
                     std::abs(half.px[i] - whole.px[i]) / half.m[i], std::abs(half.py[i] - whole.py[i]) / half.m[i]});
  const ParticleState b = joined(ParticleState{}, half, across.size(), half.size());
  L_away = angular_momentum(b);  // about the origin: the drop has P = 0 to round-off
  M_away = total_mass(b);
  CHECK(dmax < 1e-12);
  CHECK(std::abs(L_away) <= 1e-14 * M_away);  // M U L, U = 1 m/s and L ~ 1 m
}
