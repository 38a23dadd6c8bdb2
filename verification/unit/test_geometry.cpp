// Exact top-hat geometry (docs/method.md 3.2-3.8): analytic two-disc and wall cases, degenerate sweep
// events, the flat-row free surface, and thread-count determinism.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <omp.h>

#include "fvpm/geometry.hpp"
#include "fvpm/neighbours.hpp"

using fvpm::Disc;
using fvpm::Geometry;
using fvpm::NeighbourList;
using fvpm::Solids;
using fvpm::Vec2;
using fvpm::Wall;

namespace {

constexpr double pi = 3.141592653589793;

struct Setup {
  std::vector<double> x, y, R;
  Solids solids;
  NeighbourList nbr;
  Geometry g;
  void add(double px, double py, double r) {
    x.push_back(px);
    y.push_back(py);
    R.push_back(r);
  }
  Setup& run() {
    fvpm::build_neighbours(x, y, R, nbr);
    fvpm::compute_geometry(x, y, R, solids, nbr, g);
    return *this;
  }
  int n() const { return static_cast<int>(x.size()); }
  // slot of j in i's list, -1 if not neighbours
  int slot(int i, int j) const {
    for (int s = nbr.offset[i]; s < nbr.offset[i + 1]; ++s)
      if (nbr.index[s] == j) return s;
    return -1;
  }
  Vec2 beta(int i, int j) const {
    const int s = slot(i, j);
    return s < 0 ? Vec2(0, 0) : g.beta[s];
  }
  Vec2 beta_solid(int i) const {
    Vec2 b(0, 0);
    for (int f = g.solid_face_offset[i]; f < g.solid_face_offset[i + 1]; ++f) b += g.solid_faces[f].beta;
    return b;
  }
  // max_i |sum_j beta_ij + sum_b beta_ib + E_i| / R_i
  double closure() const {
    double r = 0;
    for (int i = 0; i < n(); ++i) {
      Vec2 s = g.E[i] + beta_solid(i);
      for (int q = nbr.offset[i]; q < nbr.offset[i + 1]; ++q) s += g.beta[q];
      r = std::max(r, s.norm() / R[i]);
    }
    return r;
  }
  bool all_finite() const {
    auto ok = [](const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); };
    for (int i = 0; i < n(); ++i)
      if (!std::isfinite(g.V[i]) || !ok(g.E[i])) return false;
    for (size_t s = 0; s < g.beta.size(); ++s)
      if (!ok(g.beta[s]) || !ok(g.gamma_ij[s]) || !ok(g.gamma_ji[s])) return false;
    for (const auto& a : g.arcs)
      if (!std::isfinite(a.theta_a) || !std::isfinite(a.theta_b) || !ok(a.point_a) || !ok(a.point_b)) return false;
    for (const auto& f : g.solid_faces)
      if (!ok(f.beta)) return false;
    return true;
  }
  double sum_V() const {
    double s = 0;
    for (double v : g.V) s += v;
    return s;
  }
  int arcs_of(int i) const {
    int c = 0;
    for (const auto& a : g.arcs) c += a.i == i;
    return c;
  }
};

// Area of the intersection of two discs at distance d (the lens).
double lens_area(double r1, double r2, double d) {
  if (d >= r1 + r2) return 0.0;
  if (d <= std::abs(r1 - r2)) return pi * std::min(r1, r2) * std::min(r1, r2);
  const double a1 = std::acos((d * d + r1 * r1 - r2 * r2) / (2 * d * r1));
  const double a2 = std::acos((d * d + r2 * r2 - r1 * r1) / (2 * d * r2));
  return r1 * r1 * a1 + r2 * r2 * a2 -
         0.5 * std::sqrt((-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2));
}

// Half chord of two circles at distance d.
double half_chord(double r1, double r2, double d) {
  const double a = (d * d + r1 * r1 - r2 * r2) / (2 * d);
  return std::sqrt(r1 * r1 - a * a);
}

// |union of discs minus solids| by rows y_k = y0 + (k + 1/2) h with exact chord lengths per row
// (independent of the sweep; error O(h^1.5) from the tops and bottoms of the circles).
double union_area_rows(const Setup& s, double h, double y0) {
  double ylo = 1e300, yhi = -1e300;
  for (int i = 0; i < s.n(); ++i) {
    ylo = std::min(ylo, s.y[i] - s.R[i]);
    yhi = std::max(yhi, s.y[i] + s.R[i]);
  }
  double total = 0;
  for (long k = static_cast<long>(std::floor((ylo - y0) / h)) - 1; y0 + (k + 0.5) * h < yhi; ++k) {
    const double yr = y0 + (k + 0.5) * h;
    std::vector<std::pair<double, double>> iv;
    for (int i = 0; i < s.n(); ++i) {
      const double dy = yr - s.y[i];
      if (std::abs(dy) < s.R[i]) {
        const double c = std::sqrt(s.R[i] * s.R[i] - dy * dy);
        iv.push_back({s.x[i] - c, s.x[i] + c});
      }
    }
    bool in = true;
    for (const Wall& w : s.solids.walls)  // horizontal walls only in these tests
      if (!((yr - w.point.y()) * w.normal.y() > 0)) in = false;
    if (!in || iv.empty()) continue;
    std::sort(iv.begin(), iv.end());
    double lo = iv[0].first, hi = iv[0].second;
    auto add = [&](double a, double b) {
      double l = b - a;
      for (const Disc& d : s.solids.discs) {
        const double dy = yr - d.centre.y();
        if (std::abs(dy) >= d.radius) continue;
        const double c = std::sqrt(d.radius * d.radius - dy * dy);
        l -= std::max(0.0, std::min(b, d.centre.x() + c) - std::max(a, d.centre.x() - c));
      }
      total += l * h;
    };
    for (size_t q = 1; q < iv.size(); ++q) {
      if (iv[q].first <= hi) hi = std::max(hi, iv[q].second);
      else { add(lo, hi); lo = iv[q].first; hi = iv[q].second; }
    }
    add(lo, hi);
  }
  return total;
}

}  // namespace

TEST_CASE("two equal discs: beta_ij is the common chord, V sums to the union", "[geometry]") {
  for (double d : {0.3, 1.0, 1.7, 1.999}) {
    Setup s;
    s.add(0.1, -0.2, 1.0);
    s.add(0.1 + d * std::cos(0.4), -0.2 + d * std::sin(0.4), 1.0);
    s.run();
    const Vec2 e(std::cos(0.4), std::sin(0.4));
    const double a = std::sqrt(1.0 - d * d / 4);
    REQUIRE((s.beta(0, 1) - 2 * a * e).norm() <= 1e-14);
    REQUIRE((s.beta(1, 0) + 2 * a * e).norm() <= 1e-14);
    // gamma_ij = a e_ij, gamma_ji = -a e_ij (docs/method.md 3.3)
    const int q = s.slot(0, 1);
    REQUIRE((s.g.gamma_ij[q] - a * e).norm() <= 1e-14);
    REQUIRE((s.g.gamma_ji[q] + a * e).norm() <= 1e-14);
    const double lens = lens_area(1, 1, d);
    REQUIRE(s.sum_V() == Approx(2 * pi - lens).epsilon(1e-14));
    REQUIRE(s.g.V[0] == Approx(pi - lens / 2).epsilon(1e-14));
    REQUIRE(s.g.V[1] == Approx(pi - lens / 2).epsilon(1e-14));
    REQUIRE(s.closure() <= 1e-14);
    REQUIRE(s.g.free_surface[0] == 1);
    REQUIRE(s.g.free_surface[1] == 1);
  }
}

TEST_CASE("two unequal discs: common chord, lens split in halves", "[geometry]") {
  // includes a small disc whose centre lies inside the big one and an arc longer than half a circle
  for (auto [r2, d] : {std::pair{0.6, 0.9}, std::pair{0.6, 0.5}, std::pair{1.4, 0.7}, std::pair{0.3, 0.85}}) {
    Setup s;
    s.add(-0.3, 0.2, 1.0);
    s.add(-0.3 + d, 0.2, r2);
    s.run();
    const double h = half_chord(1.0, r2, d);
    REQUIRE((s.beta(0, 1) - Vec2(2 * h, 0)).norm() <= 1e-14);
    const double lens = lens_area(1.0, r2, d);
    REQUIRE(s.g.V[0] == Approx(pi - lens / 2).epsilon(1e-13));
    REQUIRE(s.g.V[1] == Approx(pi * r2 * r2 - lens / 2).epsilon(1e-13));
    REQUIRE(s.sum_V() == Approx(pi * (1 + r2 * r2) - lens).epsilon(1e-14));
    REQUIRE(s.closure() <= 1e-14);
  }
}

TEST_CASE("lens of three mutually overlapping discs: V sum equals the union area", "[geometry]") {
  Setup s;
  s.add(0.0, 0.0, 1.0);
  s.add(0.8, 0.1, 0.9);
  s.add(0.3, 0.7, 1.1);
  s.run();
  REQUIRE(s.closure() <= 1e-14);
  REQUIRE(s.sum_V() == Approx(union_area_rows(s, 2e-5, 0.0)).epsilon(1e-7));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i != j) REQUIRE((s.beta(i, j) + s.beta(j, i)).norm() == 0.0);
}

TEST_CASE("particle near a wall: beta_ib = chord length times the fluid's outward normal", "[geometry]") {
  for (double yc : {0.3, 0.9, 1e-3}) {
    Setup s;
    s.solids.walls.push_back(Wall{});  // y = 0, fluid above
    s.add(0.2, yc, 1.0);
    s.run();
    const double c = std::sqrt(1 - yc * yc);
    REQUIRE(s.g.solid_faces.size() == 1);
    REQUIRE((s.beta_solid(0) - Vec2(0, -2 * c)).norm() <= 1e-14);
    REQUIRE(s.g.solid_faces[0].distance == Approx(yc));
    REQUIRE((s.g.E[0] - Vec2(0, 2 * c)).norm() <= 1e-14);  // exposed arc above the wall
    REQUIRE(s.closure() <= 1e-14);
    // V = area of the disc above the wall (circular segment on the centre's side)
    const double seg = std::acos(yc) - yc * c;  // area below the wall, R = 1
    REQUIRE(s.g.V[0] == Approx(pi - seg).epsilon(1e-14));
    REQUIRE(s.arcs_of(0) == 1);
    const auto& a = s.g.arcs[0];
    REQUIRE(a.start.is_solid());
    REQUIRE(a.end.is_solid());
    REQUIRE(a.start.solid() == 0);
  }
}

TEST_CASE("two particles on a wall: the wall chord is split where the supports overlap", "[geometry]") {
  Setup s;
  s.solids.walls.push_back(Wall{});
  s.add(0.0, 0.5, 1.0);
  s.add(0.8, 0.3, 1.0);
  s.run();
  const double c0 = std::sqrt(1 - 0.25), c1 = std::sqrt(1 - 0.09);
  const double overlap = c0 - (0.8 - c1);  // [0.8 - c1, c0]
  REQUIRE((s.beta_solid(0) - Vec2(0, -(2 * c0 - overlap / 2))).norm() <= 1e-14);
  REQUIRE((s.beta_solid(1) - Vec2(0, -(2 * c1 - overlap / 2))).norm() <= 1e-14);
  REQUIRE(s.closure() <= 1e-14);
  REQUIRE(s.sum_V() == Approx(union_area_rows(s, 2e-5, 0.0)).epsilon(1e-7));
}

TEST_CASE("three circles crossing a circle at one point: no NaN, closure, union area", "[geometry]") {
  // P = (1, 0) lies on circle 0; circles 1..3 all pass through P, so six event angles coincide.
  Setup s;
  s.add(0.0, 0.0, 1.0);
  for (auto [rho, phi] : {std::pair{0.7, 150.0}, std::pair{0.9, 200.0}, std::pair{0.6, 250.0}}) {
    const double t = phi * pi / 180;
    s.add(1.0 + rho * std::cos(t), rho * std::sin(t), rho);
  }
  s.run();
  REQUIRE(s.all_finite());
  REQUIRE(s.closure() <= 1e-13);
  REQUIRE(s.sum_V() == Approx(union_area_rows(s, 2e-5, 0.0)).epsilon(1e-7));
  // the same with a fourth circle through P and a wall x = 1 through P (fluid at x < 1), to which
  // circle 0 is tangent at P
  s.add(1.0 + 0.5 * std::cos(2.0), 0.5 * std::sin(2.0), 0.5);
  s.solids.walls.push_back(Wall{Vec2(1.0, 0.0), Vec2(-1.0, 0.0)});
  s.run();
  REQUIRE(s.all_finite());
  REQUIRE(s.closure() <= 1e-13);
  for (int i = 0; i < s.n(); ++i) REQUIRE(s.g.V[i] > 0.0);
}

TEST_CASE("coincident centres", "[geometry]") {
  // Centres closer than 1e-12 R with equal radii take the d -> 0+ limit along +x for the higher
  // index: each covers the facing half of the other's circle, beta_01 is the diameter chord,
  // V_i = pi R^2 / 2. Treating them as covering each other fully would count the jump of psi_i
  // across the common circle twice (V_i = 0).
  SECTION("equal radii: each has half the disc") {
    Setup s;
    s.add(0.4, 0.4, 0.5);
    s.add(0.4, 0.4, 0.5);
    s.run();
    REQUIRE(s.all_finite());
    REQUIRE(s.beta(0, 1).x() == Approx(1.0).epsilon(1e-15));  // 2R along the canonical +x
    REQUIRE(std::abs(s.beta(0, 1).y()) <= 1e-15);
    REQUIRE(s.closure() <= 1e-14);
    CHECK(s.g.V[0] == Approx(pi * 0.25 / 2).epsilon(1e-12));
    CHECK(s.g.V[1] == Approx(pi * 0.25 / 2).epsilon(1e-12));
  }
  SECTION("equal radii, centres 1e-13 R apart: the limit from d = 2e-12 R") {
    Setup s;
    s.add(0.0, 0.0, 1.0);
    s.add(1e-13, 0.0, 1.0);
    s.run();
    REQUIRE(s.all_finite());
    CHECK(s.g.V[0] == Approx(pi / 2).epsilon(1e-11));
    CHECK(s.g.V[1] == Approx(pi / 2).epsilon(1e-11));
  }
  SECTION("unequal radii: the small disc is shared, the big circle is exposed") {
    Setup s;
    s.add(0.4, 0.4, 0.5);
    s.add(0.4, 0.4, 0.2);
    s.run();
    REQUIRE(s.all_finite());
    REQUIRE(s.g.V[0] == Approx(pi * (0.25 - 0.04 / 2)).epsilon(1e-14));
    REQUIRE(s.g.V[1] == Approx(pi * 0.04 / 2).epsilon(1e-14));
    REQUIRE(s.g.free_surface[0] == 1);
    REQUIRE(s.g.free_surface[1] == 0);
    REQUIRE(s.closure() <= 1e-14);
  }
  SECTION("a third particle overlapping the coincident pair (full mutual cover would leave closure 0.52 R)") {
    Setup s;
    s.add(0.0, 0.0, 1.0);
    s.add(0.0, 0.0, 1.0);
    s.add(1.2, 0.3, 1.0);
    s.run();
    REQUIRE(s.all_finite());
    REQUIRE(s.closure() <= 1e-14);
    REQUIRE(s.sum_V() == Approx(union_area_rows(s, 2e-5, 0.0)).epsilon(1e-7));
  }
}

TEST_CASE("tangent circles do not interact", "[geometry]") {
  SECTION("external tangency") {
    Setup s;
    s.add(0.0, 0.0, 1.0);
    s.add(2.0, 0.0, 1.0);
    s.add(2.0, 1.5, 0.5);  // tangent to the second one
    s.run();
    REQUIRE(s.nbr.count(0) == 0);
    REQUIRE(s.nbr.count(1) == 0);
    REQUIRE(s.all_finite());
    REQUIRE(s.g.V[0] == Approx(pi).epsilon(1e-15));
    REQUIRE(s.g.V[2] == Approx(pi * 0.25).epsilon(1e-15));
    REQUIRE(s.g.E[0].norm() <= 1e-15);  // a fully exposed circle: closed normal integral
    REQUIRE(s.g.free_surface[0] == 1);
    REQUIRE(s.closure() <= 1e-15);
  }
  SECTION("internal tangency") {
    Setup s;
    s.add(0.0, 0.0, 1.0);
    s.add(0.5, 0.0, 0.5);
    s.run();
    REQUIRE(s.all_finite());
    REQUIRE(s.g.V[1] == Approx(pi * 0.25 / 2).epsilon(1e-14));
    REQUIRE(s.g.V[0] == Approx(pi - pi * 0.25 / 2).epsilon(1e-14));
    REQUIRE(s.g.free_surface[1] == 0);
    REQUIRE(s.g.free_surface[0] == 1);
    REQUIRE(s.closure() <= 1e-14);
  }
  SECTION("nearly tangent (overlap 1e-13 R)") {
    Setup s;
    s.add(0.0, 0.0, 1.0);
    s.add(2.0 - 1e-13, 0.0, 1.0);
    s.run();
    REQUIRE(s.all_finite());
    REQUIRE(s.closure() <= 1e-14);
    REQUIRE(s.beta(0, 1).x() == Approx(2 * std::sqrt(1.0 - (1 - 0.5e-13) * (1 - 0.5e-13))).epsilon(1e-2));
  }
}

TEST_CASE("particle touching a wall", "[geometry]") {
  for (double s_ : {1.0, 1.0 - 1e-13, 1.0 + 1e-13, 1e-13}) {
    Setup s;
    s.solids.walls.push_back(Wall{});
    s.add(0.0, s_, 1.0);
    s.add(0.7, s_ + 0.2, 1.0);
    s.run();
    INFO("distance " << s_);
    REQUIRE(s.all_finite());
    REQUIRE(s.closure() <= 1e-13);
  }
}

TEST_CASE("particle touching a solid disc", "[geometry]") {
  for (double gap : {0.0, 1e-13, -1e-13}) {
    Setup s;
    s.solids.discs.push_back(Disc{Vec2(0.0, 0.0), 0.5});
    s.add(1.5 + gap, 0.0, 1.0);  // support circle tangent to the body (internally for gap 0)
    s.add(1.2, 0.8, 1.0);
    s.run();
    INFO("gap " << gap);
    REQUIRE(s.all_finite());
    REQUIRE(s.closure() <= 1e-13);
  }
}

TEST_CASE("flat row: exposed arc 60..120 degrees, |E_i| = dx", "[geometry]") {
  // Top row of a 21 x 5 square lattice, R = dx.
  const double dx = 0.01;
  Setup s;
  const int nx = 21, ny = 5;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) s.add(0.3 + i * dx, -0.1 + j * dx, dx);
  s.run();
  REQUIRE(s.closure() <= 1e-13);
  for (int i = 2; i < nx - 2; ++i) {
    const int k = (ny - 1) * nx + i;  // top row
    INFO("particle " << k);
    REQUIRE(s.g.free_surface[k] == 1);
    REQUIRE(s.arcs_of(k) == 1);
    const auto& a = *std::find_if(s.g.arcs.begin(), s.g.arcs.end(), [&](const auto& r) { return r.i == k; });
    REQUIRE(a.theta_a == Approx(pi / 3).margin(1e-12));
    REQUIRE(a.theta_b == Approx(2 * pi / 3).margin(1e-12));
    REQUIRE(s.g.E[k].norm() == Approx(dx).epsilon(1e-12));
    REQUIRE((s.g.E[k] - Vec2(0, dx)).norm() <= 1e-14);
    // ends: the right neighbour's circle at 60 deg, the left neighbour's at 120 deg
    REQUIRE(a.start.who == k + 1);
    REQUIRE(a.end.who == k - 1);
    REQUIRE((a.point_a - Vec2(s.x[k] + dx / 2, s.y[k] + dx * std::sqrt(3.0) / 2)).norm() <= 1e-15);
    // sum_j beta_ij = -E_i: uniform pressure pushes the surface particle outward
    Vec2 sb(0, 0);
    for (int q = s.nbr.offset[k]; q < s.nbr.offset[k + 1]; ++q) sb += s.g.beta[q];
    REQUIRE((sb + Vec2(0, dx)).norm() <= 1e-14);
  }
  for (int j = 1; j < ny - 1; ++j)
    for (int i = 1; i < nx - 1; ++i) REQUIRE(s.g.free_surface[j * nx + i] == 0);
}

TEST_CASE("geometry is bit-identical for 1 and 2 threads", "[geometry]") {
  std::mt19937_64 rng(4242);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  Setup s;
  s.solids.walls.push_back(Wall{Vec2(0.0, -0.4), Vec2(0.0, 1.0)});
  s.solids.discs.push_back(Disc{Vec2(0.2, 0.25), 0.12});
  while (s.n() < 3000) {
    const double px = u() - 0.5, py = u() - 0.5;
    if (py <= -0.4 + 1e-9 || std::hypot(px - 0.2, py - 0.25) <= 0.12 + 1e-9) continue;
    s.add(px, py, 0.02 * (0.8 + 0.4 * u()));
  }
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  Setup a = s;
  a.run();
  omp_set_num_threads(2);
  Setup b = s;
  b.run();
  omp_set_num_threads(saved);
  auto same = [](const auto& p, const auto& q) {
    return p.size() == q.size() && std::memcmp(p.data(), q.data(), p.size() * sizeof(p[0])) == 0;
  };
  REQUIRE(same(a.nbr.offset, b.nbr.offset));
  REQUIRE(same(a.nbr.index, b.nbr.index));
  REQUIRE(same(a.nbr.rev, b.nbr.rev));
  REQUIRE(same(a.g.V, b.g.V));
  REQUIRE(same(a.g.E, b.g.E));
  REQUIRE(same(a.g.beta, b.g.beta));
  REQUIRE(same(a.g.gamma_ij, b.g.gamma_ij));
  REQUIRE(same(a.g.free_surface, b.g.free_surface));
  REQUIRE(a.g.arcs.size() == b.g.arcs.size());
  REQUIRE(a.g.arcs.size() > 100);
  for (size_t k = 0; k < a.g.arcs.size(); ++k) {
    const auto &p = a.g.arcs[k], &q = b.g.arcs[k];
    REQUIRE(p.i == q.i);
    REQUIRE(std::memcmp(&p.theta_a, &q.theta_a, sizeof(double)) == 0);
    REQUIRE(std::memcmp(&p.theta_b, &q.theta_b, sizeof(double)) == 0);
    REQUIRE(p.start.who == q.start.who);
    REQUIRE(p.end.who == q.end.who);
    REQUIRE(p.point_a == q.point_a);
    REQUIRE(p.point_b == q.point_b);
  }
  REQUIRE(a.g.solid_faces.size() == b.g.solid_faces.size());
  for (size_t k = 0; k < a.g.solid_faces.size(); ++k) REQUIRE(a.g.solid_faces[k].beta == b.g.solid_faces[k].beta);
  REQUIRE(a.closure() <= 1e-13);
}
