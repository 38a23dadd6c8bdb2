// Walls and contact angles: wall pressure (mirror-state AUSM+-up), impermeability, the adhesion
// force of eq. (17), the wall-approach transport correction, and the contact-angle measurement.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "fvpm/contact_angle.hpp"
#include "fvpm/physics.hpp"
#include "fvpm/setup.hpp"
#include "fvpm/surface_tension.hpp"
#include "fvpm/walls.hpp"

using namespace fvpm;

namespace {

constexpr double pi = std::numbers::pi;
double rad(double deg) { return deg * pi / 180.0; }

Solids floor_wall(double theta_e) {
  Solids s;
  Wall w;
  w.point = Vec2(0, 0);
  w.normal = Vec2(0, 1);
  w.theta_e = theta_e;
  s.walls.push_back(w);
  return s;
}

// A square n x n lattice drop resting on the floor y = 0 (setup.cpp), at rest, m = rho0 V_i.
ParticleState drop_on_floor(int n, double theta_e, double jitter = 0.0) {
  Scene sc;
  sc.drop.L_over_dx = n;
  sc.drop.on_wall = 0;
  sc.drop.jitter = jitter;
  sc.kernel.R_over_dx = jitter > 0 ? 1.2 : 1.0;
  sc.walls.emplace_back();
  sc.walls[0].theta_e = theta_e;
  ParticleState s = make_drop_lattice(sc);
  initialise_at_rest(s, floor_wall(theta_e), 1.0);
  return s;
}

}  // namespace

TEST_CASE("walls: at rest the wall pressure is p_i and pushes the particle off the wall", "[walls]") {
  const Vec2 N(0.6, 0.8);            // wall normal into the fluid
  const Vec2 beta = -0.37 * N;       // beta_ib = |beta_ib| n_b, n_b = -N (into the wall)
  for (double p : {0.0, 3.5, -1.25, 1234.5}) {
    const FaceState s{1.02, Vec2(0, 0), p, 10.0};
    const WallPressure w = wall_pressure(s, beta, Vec2(0, 0));
    CHECK(w.p_b == p);                                  // exact: P5+(0) = 1/2, p_u = 0
    const Vec2 flux = w.p_b * beta;                     // momentum flux through the face: p |beta| along -N
    CHECK((flux - p * 0.37 * (-N)).norm() <= 1e-15 * (1 + std::abs(p)));
    const Vec2 F = wall_pressure_force(s, beta, Vec2(0, 0));
    CHECK((F - p * 0.37 * N).norm() <= 1e-15 * (1 + std::abs(p)));  // rate on the particle: into the fluid
  }
}

TEST_CASE("walls: mirror state reflects the relative normal velocity and keeps the tangential one", "[walls]") {
  const Vec2 n = Vec2(1, -2).normalized(), ub(0.3, -0.1);
  const FaceState s{0.98, Vec2(1.5, 0.7), 2.0, 9.5};
  const FaceState m = wall_mirror_state(s, n, ub);
  CHECK(m.rho == s.rho);
  CHECK(m.p == s.p);
  CHECK(m.c == s.c);
  CHECK((m.u - ub).dot(n) == Approx(-(s.u - ub).dot(n)).epsilon(1e-15));
  const Vec2 t(-n.y(), n.x());
  CHECK((m.u - ub).dot(t) == Approx((s.u - ub).dot(t)).epsilon(1e-15));
}

TEST_CASE("walls: impermeable: the mirror state carries no mass, a particle moving in raises p_b", "[walls]") {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const Vec2 n = Vec2(U(gen), U(gen)).normalized(), ub(0.2 * U(gen), 0.2 * U(gen));
    const FaceState s{1.0 + 0.05 * U(gen), Vec2(2 * U(gen), 2 * U(gen)), 5 * U(gen), 10.0 + U(gen)};
    const WallPressure w = wall_pressure(s, 0.5 * n, ub);
    // AUSM+-up's mass flux is zero up to the rounding of the mirrored velocity (never applied).
    CHECK(std::abs(w.mdot) <= 1e-14 * s.rho * s.c);
    const double q = (s.u - ub).dot(n);  // > 0: moving into the wall
    if (std::abs(q) > 1e-3 * s.c) CHECK((w.p_b - s.p) * q > 0.0);
  }
}

TEST_CASE("walls: a drop on a wall exchanges no mass with it (rates of a moving drop)", "[walls]") {
  ParticleState s = drop_on_floor(8, 70.0, 0.1);
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int i = 0; i < s.size(); ++i) {
    s.px[i] = 0.3 * U(gen) * s.m[i];
    s.py[i] = 0.3 * U(gen) * s.m[i];
  }
  PhysicsConfig cfg;
  cfg.viscous.mu = 0.05;
  cfg.surface_tension.sigma = 1.0;
  const Physics ph(cfg, floor_wall(70.0));
  StageWork w;
  PhaseTimers t;
  Rates r;
  ph.prepare(s, w, t);
  REQUIRE(!w.geo.solid_faces.empty());
  ph.rates(s, w, r, t);
  double M = 0, dM = 0;
  for (int i = 0; i < s.size(); ++i) {
    M += s.m[i];
    dM += r.m[i];
  }
  CHECK(std::abs(dM) <= 1e-15 * M);  // interparticle fluxes cancel, the wall adds none
}

TEST_CASE("walls: n_t points from the contact point into the liquid", "[walls][adhesion]") {
  const Vec2 N(0, 1);
  // Right edge of a drop: contact point to the right of the particle's foot point.
  CHECK((contact_tangent(Vec2(1.0, 0), N, Vec2(0.9, 0)) - Vec2(-1, 0)).norm() == 0.0);
  // Left edge.
  CHECK((contact_tangent(Vec2(-1.0, 0), N, Vec2(-0.9, 0)) - Vec2(1, 0)).norm() == 0.0);
}

TEST_CASE("walls: adhesion (eq. 17) restores the contact angle and vanishes at theta_e", "[walls][adhesion]") {
  const double sigma = 0.7;
  const Vec2 N(0, 1), n_t(-1, 0);  // right contact line: liquid to the left
  // Cohesive force on the contact particle at dynamic angle theta_d from n_t, through the liquid.
  auto Fc = [&](double theta_d) { return sigma * (std::cos(rad(theta_d)) * n_t + std::sin(rad(theta_d)) * N); };
  for (double theta_e : {30.0, 80.0, 90.0, 110.0, 150.0}) {
    // Equilibrium: nothing left along the wall, nothing normal to it.
    CHECK(adhesion_force(Fc(theta_e), n_t, sigma, theta_e).norm() <= 1e-15);
    for (double dtheta : {-20.0, -2.0, 2.0, 20.0}) {
      const double theta_d = theta_e + dtheta;
      if (theta_d <= 0 || theta_d >= 180) continue;
      const Vec2 F = adhesion_force(Fc(theta_d), n_t, sigma, theta_e);
      CHECK(F.dot(N) == 0.0);  // tangential only
      CHECK(F.norm() == Approx(sigma * std::abs(std::cos(rad(theta_d)) - std::cos(rad(theta_e)))).epsilon(1e-12));
      // theta_d < theta_e (over-spread): pulled back into the liquid (+n_t); theta_d > theta_e: pushed out.
      if (dtheta < 0) CHECK(F.dot(n_t) > 0.0);
      else CHECK(F.dot(n_t) < 0.0);
    }
  }
}

TEST_CASE("walls: contact particles of a lattice drop get eq. (17), the rest cohesion", "[walls][adhesion]") {
  for (double theta_e : {60.0, 120.0}) {
    const ParticleState s = drop_on_floor(6, theta_e);
    const Solids solids = floor_wall(theta_e);
    NeighbourList nbr;
    Geometry g;
    build_neighbours(s.x, s.y, s.R, nbr);
    compute_geometry(s.x, s.y, s.R, solids, nbr, g);
    std::vector<double> fx(s.size(), 0.0), fy(s.size(), 0.0);
    SurfaceTensionWork work;
    add_surface_tension(s.x, s.y, s.R, g, solids, 1.0, work, fx, fy);
    // Two contact points, the bottom corners; at t = 0 the chord to the particle above is vertical
    // (theta_d = 90 deg), so eq. (17) is -sigma cos(theta_e) n_t: outward for theta_e < 90.
    REQUIRE(work.contacts.size() == 2);
    Vec2 reaction(0, 0);
    for (const ContactPoint& c : work.contacts) {
      CHECK(c.cos_theta_d == Approx(0.0).margin(1e-12));
      CHECK((c.F - (-std::cos(rad(theta_e))) * c.n_t).norm() <= 1e-12);
      const double outward = c.F.dot(Vec2(s.x[c.i] > 0 ? 1.0 : -1.0, 0.0));
      if (theta_e < 90) CHECK(outward > 0.0);
      else CHECK(outward < 0.0);
      CHECK(Vec2(fx[c.i], fy[c.i]).isApprox(c.F, 1e-12));  // its only vertex
      reaction += c.F_c - c.F;
    }
    // Momentum: fluid + the wall's reaction = 0.
    Vec2 total(0, 0);
    for (int i = 0; i < s.size(); ++i) total += Vec2(fx[i], fy[i]);
    CHECK((total + reaction).norm() <= 1e-13);
    // Symmetric about x = 0: the two contact forces mirror each other.
    CHECK(work.contacts[0].F.x() == Approx(-work.contacts[1].F.x()).epsilon(1e-14));
  }
}

TEST_CASE("walls: without solids every vertex is one equal and opposite pair force", "[walls][cohesion]") {
  Scene sc;
  sc.drop.L_over_dx = 7;
  sc.drop.jitter = 0.2;
  sc.kernel.R_over_dx = 1.3;
  const ParticleState s = make_drop_lattice(sc);
  NeighbourList nbr;
  Geometry g;
  build_neighbours(s.x, s.y, s.R, nbr);
  compute_geometry(s.x, s.y, s.R, Solids{}, nbr, g);
  std::vector<double> fx(s.size(), 0.0), fy(s.size(), 0.0);
  add_cohesion(s.x, s.y, s.R, g, 1.0, fx, fy);
  Vec2 total(0, 0);
  double magnitude = 0;
  for (int i = 0; i < s.size(); ++i) {
    total += Vec2(fx[i], fy[i]);
    magnitude += std::hypot(fx[i], fy[i]);
  }
  CHECK(magnitude > 1.0);
  CHECK(total.norm() <= 1e-14);
  // Each vertex once: here every vertex is seen from both of its particles' arcs, and the summed
  // force magnitude is sigma per vertex pair side, i.e. sigma times the number of arc ends.
  std::size_t particle_ends = 0;
  for (const ExposedArc& a : g.arcs) particle_ends += a.start.is_particle() + a.end.is_particle();
  CHECK(particle_ends % 2 == 0);
  SurfaceTensionWork work;
  std::vector<double> gx(s.size(), 0.0), gy(s.size(), 0.0);
  add_surface_tension(s.x, s.y, s.R, g, Solids{}, 1.0, work, gx, gy);
  CHECK(work.contacts.empty());
  std::vector<std::size_t> ends(s.size(), 0);
  for (const ExposedArc& a : g.arcs) ends[a.i] += a.start.is_particle() + a.end.is_particle();
  // A particle with a single exposed arc has two vertices: its force is the sum of two unit pulls.
  for (int i = 0; i < s.size(); ++i)
    if (ends[i] == 0) CHECK(std::hypot(gx[i], gy[i]) == 0.0);
}

TEST_CASE("walls: the approach correction slows a centre in the wall layer, normal to the wall only", "[walls]") {
  const Vec2 N(0, 1), ub(0, 0);
  // Approaching: normal speed scaled by s / layer, tangential speed untouched.
  const Vec2 u(0.3, -0.8);
  const Vec2 d = wall_approach_correction(u, ub, N, 0.25, 1.0);
  CHECK((u + d).dot(N) == Approx(0.25 * u.dot(N)).epsilon(1e-14));
  CHECK((u + d).x() == u.x());
  // Receding, at rest, or outside the layer: untouched.
  CHECK(wall_approach_correction(Vec2(0.3, 0.8), ub, N, 0.25, 1.0).norm() == 0.0);
  CHECK(wall_approach_correction(Vec2(0, 0), ub, N, 0.25, 1.0).norm() == 0.0);
  CHECK(wall_approach_correction(u, ub, N, 1.5, 1.0).norm() == 0.0);
  // Relative to a moving wall.
  const Vec2 d2 = wall_approach_correction(Vec2(0.1, 0.2), Vec2(0.0, 0.5), N, 0.5, 1.0);
  CHECK(d2.y() == Approx(0.15).epsilon(1e-14));
}

TEST_CASE("walls: a centre that reaches a wall stops the stage with the particle named", "[walls]") {
  ParticleState s = drop_on_floor(4, 90.0);
  s.y[5] = -1e-4;
  PhysicsConfig cfg;
  const Physics ph(cfg, floor_wall(90.0));
  StageWork w;
  PhaseTimers t;
  try {
    ph.prepare(s, w, t);
    FAIL("no error");
  } catch (const SolidCrossingError& e) {
    CHECK(e.particle == 5);
    CHECK(e.solid == 0);
    CHECK(e.distance == Approx(-1e-4));
    CHECK(std::string(e.what()).find("particle 5") != std::string::npos);
  }
}

TEST_CASE("contact angle: circle fit is exact on points of a circle", "[walls][contact_angle]") {
  const Vec2 c(0.3, -0.2);
  const double r = 1.7;
  for (double span : {2 * pi, pi / 2, 0.3}) {
    std::vector<Vec2> pts;
    for (int k = 0; k < 25; ++k) {
      const double a = 0.4 + span * k / 24.0;
      pts.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
    }
    const CircleFit f = fit_circle(pts);
    REQUIRE(f.ok);
    CHECK((f.centre - c).norm() <= 1e-12);
    CHECK(f.radius == Approx(r).epsilon(1e-12));
    CHECK(f.rms <= 1e-12);
  }
  CHECK_FALSE(fit_circle({Vec2(0, 0), Vec2(1, 1)}).ok);
  CHECK_FALSE(fit_circle({Vec2(0, 0), Vec2(1, 1), Vec2(2, 2), Vec2(3, 3)}).ok);  // collinear
}

TEST_CASE("contact angle: cap area inverts A = R^2 (theta - sin theta cos theta)", "[walls][contact_angle]") {
  for (double deg : {5.0, 30.0, 80.0, 90.0, 110.0, 150.0, 175.0}) {
    const double th = rad(deg), R = 0.8;
    const double A = R * R * (th - std::sin(th) * std::cos(th));
    CHECK(cap_angle_from_area(A, R) == Approx(th).epsilon(1e-12));
  }
  CHECK(std::isnan(cap_angle_from_area(4.0, 1.0)));
}

TEST_CASE("contact angle: measured on a lattice cap of known angle", "[walls][contact_angle]") {
  // Lattice centres inside a circular cap of angle theta resting on y = 0; the union of supports
  // of a circle of centres is a circle about R_s larger, so fit the cap of the centres + R_s.
  const double dx = 0.05, Rs = dx;
  for (double deg : {60.0, 120.0}) {
    const double th = rad(deg), Rc = 0.8;
    const double yc = -Rc * std::cos(th);
    ParticleState s;
    for (int a = -40; a <= 40; ++a)
      for (int b = 0; b < 40; ++b) {
        const double x = a * dx, y = (b + 0.5) * dx;
        if (std::hypot(x, y - yc) <= Rc - Rs) {
          s.x.push_back(x);
          s.y.push_back(y);
        }
      }
    s.R.assign(s.x.size(), Rs);
    NeighbourList nbr;
    Geometry g;
    const Solids solids = floor_wall(deg);
    build_neighbours(s.x, s.y, s.R, nbr);
    compute_geometry(s.x, s.y, s.R, solids, nbr, g);
    const ContactAngle ca = measure_contact_angle(s.x, s.y, s.R, g.V, g, solids, 0, {}, 2 * dx);
    REQUIRE(ca.ok);
    INFO("theta " << ca.theta << " hb " << ca.theta_hb << " area " << ca.theta_area);
    CHECK(ca.theta == Approx(deg).margin(3.0));  // lattice staircase: a few degrees, not a sign error
    CHECK(ca.theta_area == Approx(deg).margin(5.0));
    CHECK(ca.base_mid == Approx(0.0).margin(1e-12));
    CHECK(ca.contact_points == 2);
  }
}

TEST_CASE("contact angle: a half cap with its mirror line measures as the whole cap", "[walls][contact_angle]") {
  // The whole cap on a lattice with no column on x = 0, and its half x > 0 beside the mirror line
  // x = 0 (ghosts from mirror.hpp): every measured quantity is the whole cap's. Without the line's
  // images the half gives a different fit, one contact point and half the area.
  const double dx = 0.05, Rs = dx;
  for (double deg : {60.0, 135.0}) {
    const double th = rad(deg), Rc = 0.8, yc = -Rc * std::cos(th);
    ParticleState whole, half;
    for (int a = -40; a < 40; ++a)
      for (int b = 0; b < 40; ++b) {
        const double x = (a + 0.5) * dx, y = (b + 0.5) * dx;
        if (std::hypot(x, y - yc) > Rc - Rs) continue;
        for (ParticleState* s : {&whole, &half}) {
          if (s == &half && x < 0) continue;
          s->x.push_back(x);
          s->y.push_back(y);
        }
      }
    for (ParticleState* s : {&whole, &half}) {
      const int n = s->size();
      s->m.assign(n, 1.0);
      s->px.assign(n, 0.0);
      s->py.assign(n, 0.0);
      s->R.assign(n, Rs);
      s->V_evolved.assign(n, 0.0);
    }
    const Solids solids = floor_wall(deg);
    SymmetryLines line;
    line.enabled = true;
    Geometry gw, gh;
    compute_geometry_with_ghosts(whole, solids, SymmetryLines{}, gw);
    compute_geometry_with_ghosts(half, solids, line, gh);
    const ContactAngle w = measure_contact_angle(whole.x, whole.y, whole.R, gw.V, gw, solids, 0, {}, 2 * dx);
    const ContactAngle h = measure_contact_angle(half.x, half.y, half.R, gh.V, gh, solids, 0, {}, 2 * dx, line);
    const ContactAngle bare = measure_contact_angle(half.x, half.y, half.R, gh.V, gh, solids, 0, {}, 2 * dx);
    REQUIRE(w.ok);
    REQUIRE(h.ok);
    INFO("theta_e " << deg << ": whole " << w.theta << ", half with its images " << h.theta);
    CHECK(h.fit_points == w.fit_points);
    CHECK(h.contact_points == w.contact_points);
    CHECK(h.theta == Approx(w.theta).margin(1e-9));
    CHECK(h.R_c == Approx(w.R_c).epsilon(1e-12));
    CHECK(h.theta_hb == Approx(w.theta_hb).epsilon(1e-12));
    CHECK(h.theta_area == Approx(w.theta_area).epsilon(1e-12));
    CHECK(h.base == Approx(w.base).epsilon(1e-12));
    CHECK(h.base_mid == Approx(0.0).margin(1e-12));
    CHECK(bare.contact_points == 1);  // what the half alone shows (not ok: one contact point)
  }
}
