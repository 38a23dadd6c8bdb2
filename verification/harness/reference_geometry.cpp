// Brute-force reference geometry (see the header). Written from the definitions only: no code is
// shared with solver/src/geometry.cpp or circle_sweep.hpp, and the algorithms differ on purpose
// (crossing points by the chord construction and atan2, gap midpoints tested point-wise).
#include "harness/reference_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

namespace fvpm::verify::ref {
namespace {

constexpr double pi = 3.141592653589793;
constexpr double two_pi = 2.0 * pi;

double angle(double ux, double uy) {
  const double a = std::atan2(uy, ux);
  return a < 0.0 ? a + two_pi : a;
}

// Angles (seen from c) of the points where circle (c, r) meets circle (q, s). The crossing points
// are c + a e +- h e_perp with a = (d^2 + r^2 - s^2) / (2 d), h = sqrt(r^2 - a^2). Near-tangency
// (h^2 within round-off of 0) gives the tangent point; extra split angles are harmless.
void circle_circle(const Vec2& c, double r, const Vec2& q, double s, std::vector<double>& out) {
  const double ex = q.x() - c.x(), ey = q.y() - c.y();
  const double d = std::sqrt(ex * ex + ey * ey);
  if (d == 0.0) return;
  const double a = (d * d + r * r - s * s) / (2.0 * d);
  const double h2 = r * r - a * a;
  if (h2 < -1e-13 * r * r) return;
  const double h = std::sqrt(std::max(h2, 0.0));
  const double ux = ex / d, uy = ey / d;
  out.push_back(angle(a * ux - h * uy, a * uy + h * ux));
  out.push_back(angle(a * ux + h * uy, a * uy - h * ux));
}

// Angles (seen from c) where circle (c, r) meets the line through p with unit normal n.
void circle_line(const Vec2& c, double r, const Vec2& p, const Vec2& n, std::vector<double>& out) {
  const double s = (c.x() - p.x()) * n.x() + (c.y() - p.y()) * n.y();  // signed distance of c
  if (std::abs(s) > r) return;
  const double h = std::sqrt(std::max(r * r - s * s, 0.0));
  const double tx = -n.y(), ty = n.x();
  // foot point relative to c: -s n
  out.push_back(angle(-s * n.x() + h * tx, -s * n.y() + h * ty));
  out.push_back(angle(-s * n.x() - h * tx, -s * n.y() - h * ty));
}

// Sorts angles in [0, 2 pi) and merges clusters closer than tol (including across 2 pi -> 0).
void sort_merge(std::vector<double>& a, double tol) {
  std::sort(a.begin(), a.end());
  std::vector<double> m;
  for (double v : a)
    if (m.empty() || v - m.back() > tol) m.push_back(v);
  if (m.size() >= 2 && m.front() + two_pi - m.back() <= tol) m.pop_back();
  a = std::move(m);
}

// Gaps between consecutive sorted angles: (a_k, a_k+1) and the wrap (a_last, a_0 + 2 pi);
// no angle: the full circle (0, 2 pi).
template <class F>
void for_each_gap(const std::vector<double>& a, F&& f) {
  if (a.empty()) { f(0.0, two_pi); return; }
  for (size_t k = 0; k + 1 < a.size(); ++k) f(a[k], a[k + 1]);
  f(a.back(), a.front() + two_pi);
}

// Point-wise tests, written from the definitions: strictly inside a support, strictly in the fluid.
struct World {
  const std::vector<double>& x;
  const std::vector<double>& y;
  const std::vector<double>& R;
  const Solids& s;
  int covering_any(double px, double py, const std::vector<int>& cand, int skip) const {
    for (int k : cand) {
      if (k == skip) continue;
      const double ex = px - x[k], ey = py - y[k];
      if (ex * ex + ey * ey < R[k] * R[k]) return 1;
    }
    return 0;
  }
  // skip_solid: the surface being integrated along (its own test is meaningless on it).
  bool in_fluid(double px, double py, int skip_solid = -1) const {
    const int nw = static_cast<int>(s.walls.size());
    for (int b = 0; b < nw; ++b) {
      if (b == skip_solid) continue;
      const Wall& w = s.walls[b];
      if (!((px - w.point.x()) * w.normal.x() + (py - w.point.y()) * w.normal.y() > 0.0)) return false;
    }
    for (int b = 0; b < static_cast<int>(s.discs.size()); ++b) {
      if (s.disc_solid(b) == skip_solid) continue;
      const Disc& d = s.discs[b];
      const double ex = px - d.centre.x(), ey = py - d.centre.y();
      if (!(ex * ex + ey * ey > d.radius * d.radius)) return false;
    }
    return true;
  }
};

// Candidates that can reach circle i: |x_k - x_i| < R_i + R_k (with a small safety margin).
std::vector<int> candidates_of(const World& w, int i) {
  std::vector<int> c;
  for (size_t k = 0; k < w.x.size(); ++k) {
    if (static_cast<int>(k) == i) continue;
    const double ex = w.x[k] - w.x[i], ey = w.y[k] - w.y[i], s = (w.R[i] + w.R[k]) * (1.0 + 1e-12);
    if (ex * ex + ey * ey < s * s) c.push_back(static_cast<int>(k));
  }
  return c;
}

// 1/2 int (x dy - y dx) along the CCW arc of circle (c, r) from a to b, c relative to the origin.
double arc_green(const Vec2& c, double r, double a, double b) {
  return 0.5 * (r * c.x() * (std::sin(b) - std::sin(a)) - r * c.y() * (std::cos(b) - std::cos(a)) + r * r * (b - a));
}

}  // namespace

Exposure exposed_arcs(const std::vector<double>& x, const std::vector<double>& y,
                      const std::vector<double>& R, const Solids& solids, double merge_tol) {
  const int n = static_cast<int>(x.size());
  const World w{x, y, R, solids};
  Exposure ex;
  ex.exposed.assign(n, 0);
  ex.E.assign(n, Vec2(0, 0));
  ex.length.assign(n, 0.0);
  std::vector<double> ang;
  for (int i = 0; i < n; ++i) {
    const Vec2 c(x[i], y[i]);
    const std::vector<int> cand = candidates_of(w, i);
    ang.clear();
    for (int k : cand) circle_circle(c, R[i], Vec2(x[k], y[k]), R[k], ang);
    for (const Wall& wl : solids.walls) circle_line(c, R[i], wl.point, wl.normal, ang);
    for (const Disc& d : solids.discs) circle_circle(c, R[i], d.centre, d.radius, ang);
    sort_merge(ang, merge_tol);
    // Exposed gaps, in angle order; consecutive exposed gaps are joined.
    std::vector<std::pair<double, double>> gaps;
    std::vector<bool> open;
    for_each_gap(ang, [&](double a, double b) {
      const double m = 0.5 * (a + b);
      const double px = x[i] + R[i] * std::cos(m), py = y[i] + R[i] * std::sin(m);
      const bool e = w.in_fluid(px, py) && !w.covering_any(px, py, cand, i);
      gaps.push_back({a, b});
      open.push_back(e);
    });
    std::vector<std::pair<double, double>> runs;
    const size_t g = gaps.size();
    bool all = true;
    for (bool e : open) all = all && e;
    if (all) {
      runs.push_back({gaps.front().first, gaps.front().first + two_pi});
    } else {
      // start at a covered gap so runs never need joining across the start
      size_t s0 = 0;
      while (open[s0]) ++s0;
      for (size_t q = 1; q <= g; ++q) {
        const size_t k = (s0 + q) % g;
        if (!open[k]) continue;
        double a = gaps[k].first, b = gaps[k].second;
        const size_t prev = (k + g - 1) % g;
        if (q > 1 && open[prev] && !runs.empty()) {
          // continue the previous run (angles may have wrapped by 2 pi)
          double len = b - a;
          runs.back().second += len;
          continue;
        }
        runs.push_back({a, b});
      }
    }
    for (auto& r : runs) {
      double a = r.first, b = r.second;
      if (a >= two_pi) { a -= two_pi; b -= two_pi; }
      ex.arcs.push_back({i, a, b});
      ex.E[i] += R[i] * Vec2(std::sin(b) - std::sin(a), std::cos(a) - std::cos(b));
      ex.length[i] += R[i] * (b - a);
      ex.exposed[i] = 1;
    }
  }
  return ex;
}

namespace {

// The wall line b's pieces that bound the fluid, as Green terms 1/2 (A x B) relative to o: the line
// is cut where supports, other walls and bodies cross it, and a piece counts when its midpoint is
// covered and in the fluid. Parameter tau along t = rot_-90(n), so the fluid (side of n) is on the left.
// Adds to `area` term by term (the order of the sum is the reference's) and to `length`.
void add_wall_line_green(const World& w, int b, const Vec2& o, double merge_tol, double& area, double& length) {
  const auto& [x, y, R, solids] = w;
  const int n = static_cast<int>(x.size()), nw = static_cast<int>(solids.walls.size());
  const Wall& wl = solids.walls[b];
  const Vec2 nrm = wl.normal, t(nrm.y(), -nrm.x()), p0 = wl.point;
  std::vector<double> tau;
  double scale = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec2 d = Vec2(x[i], y[i]) - p0;
    const double s = d.dot(nrm);
    if (std::abs(s) >= R[i]) continue;
    const double h = std::sqrt(R[i] * R[i] - s * s), tc = d.dot(t);
    tau.push_back(tc - h);
    tau.push_back(tc + h);
    scale = std::max(scale, R[i]);
  }
  if (tau.empty()) return;
  for (int o2 = 0; o2 < nw; ++o2) {
    if (o2 == b) continue;
    const Wall& v = solids.walls[o2];
    const double tn = t.dot(v.normal);
    if (tn != 0.0) tau.push_back(-(p0 - v.point).dot(v.normal) / tn);
  }
  for (const Disc& D : solids.discs) {
    const Vec2 d = D.centre - p0;
    const double s = d.dot(nrm);
    if (std::abs(s) >= D.radius) continue;
    const double h = std::sqrt(D.radius * D.radius - s * s), tc = d.dot(t);
    tau.push_back(tc - h);
    tau.push_back(tc + h);
  }
  std::sort(tau.begin(), tau.end());
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  const double cross0 = (p0 - o).x() * t.y() - (p0 - o).y() * t.x();  // (p0 - o) x t
  for (size_t k = 0; k + 1 < tau.size(); ++k) {
    const double ta = tau[k], tb = tau[k + 1];
    if (!(tb - ta > merge_tol * scale)) continue;
    const double tm = 0.5 * (ta + tb);
    const double px = p0.x() + tm * t.x(), py = p0.y() + tm * t.y();
    if (!w.covering_any(px, py, all, -1) || !w.in_fluid(px, py, b)) continue;
    area += 0.5 * (tb - ta) * cross0;  // 1/2 (A x B) for A = p0 + ta t, B = p0 + tb t (relative to o)
    length += tb - ta;
  }
}

// The body circle bd's arcs that bound the fluid, traversed clockwise (fluid outside the body is on
// the left), as Green terms relative to o, added to `area` term by term.
void add_body_circle_green(const World& w, int bd, const Vec2& o, double merge_tol, double& area, double& length) {
  const auto& [x, y, R, solids] = w;
  const int n = static_cast<int>(x.size());
  const Disc& D = solids.discs[bd];
  std::vector<double> ang;
  bool touched = false;
  for (int i = 0; i < n; ++i) {
    const double ex_ = x[i] - D.centre.x(), ey = y[i] - D.centre.y();
    if (std::sqrt(ex_ * ex_ + ey * ey) < R[i] + D.radius) touched = true;
    circle_circle(D.centre, D.radius, Vec2(x[i], y[i]), R[i], ang);
  }
  if (!touched) return;
  for (const Wall& wl : solids.walls) circle_line(D.centre, D.radius, wl.point, wl.normal, ang);
  for (int o2 = 0; o2 < static_cast<int>(solids.discs.size()); ++o2)
    if (o2 != bd) circle_circle(D.centre, D.radius, solids.discs[o2].centre, solids.discs[o2].radius, ang);
  sort_merge(ang, merge_tol);
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  for_each_gap(ang, [&](double a, double b) {
    const double m = 0.5 * (a + b);
    const double px = D.centre.x() + D.radius * std::cos(m), py = D.centre.y() + D.radius * std::sin(m);
    if (!w.covering_any(px, py, all, -1) || !w.in_fluid(px, py, solids.disc_solid(bd))) return;
    area -= arc_green(D.centre - o, D.radius, a, b);
    length += D.radius * (b - a);
  });
}

}  // namespace

Area fluid_area_boundary(const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<double>& R, const Solids& solids, const Exposure& ex,
                         double merge_tol) {
  const int n = static_cast<int>(x.size());
  const World w{x, y, R, solids};
  Area out;
  if (n == 0) return out;
  // Origin near the cloud keeps the Green terms small (the sum is origin-independent).
  Vec2 o(0, 0);
  for (int i = 0; i < n; ++i) o += Vec2(x[i], y[i]);
  o /= n;
  double area = 0.0;
  // 1. exposed arcs, CCW about their centres (the union is on the left)
  for (const Arc& a : ex.arcs) {
    area += arc_green(Vec2(x[a.i], y[a.i]) - o, R[a.i], a.ta, a.tb);
    out.exposed_length += R[a.i] * (a.tb - a.ta);
  }
  // 2. wall lines, 3. body circles
  for (int b = 0; b < static_cast<int>(solids.walls.size()); ++b)
    add_wall_line_green(w, b, o, merge_tol, area, out.solid_length);
  for (int bd = 0; bd < static_cast<int>(solids.discs.size()); ++bd)
    add_body_circle_green(w, bd, o, merge_tol, area, out.solid_length);
  out.area = area;
  return out;
}

namespace {

// The fluid length of the row y = yr: the union of the supports' chords `iv` (sorted), clipped to
// every wall's fluid side, less the bodies' chords.
double row_fluid_length(const std::vector<std::pair<double, double>>& iv, double yr, const Solids& solids) {
  std::vector<std::pair<double, double>> u;  // union of chords
  for (const auto& p : iv) {
    if (!u.empty() && p.first <= u.back().second) u.back().second = std::max(u.back().second, p.second);
    else u.push_back(p);
  }
  double lo = -INFINITY, hi = INFINITY;
  for (const Wall& wl : solids.walls) {
    // (X - px) nx + (yr - py) ny > 0
    const double c0 = (yr - wl.point.y()) * wl.normal.y();
    if (wl.normal.x() == 0.0) {
      if (!(c0 > 0.0)) return 0.0;
      continue;
    }
    const double xs = wl.point.x() - c0 / wl.normal.x();
    if (wl.normal.x() > 0.0) lo = std::max(lo, xs); else hi = std::min(hi, xs);
  }
  if (!(lo < hi)) return 0.0;
  std::vector<std::pair<double, double>> cut;
  for (const Disc& D : solids.discs) {
    const double dy = yr - D.centre.y();
    if (std::abs(dy) >= D.radius) continue;
    const double c = std::sqrt(D.radius * D.radius - dy * dy);
    cut.push_back({D.centre.x() - c, D.centre.x() + c});
  }
  double len = 0.0;
  for (auto p : u) {
    p.first = std::max(p.first, lo);
    p.second = std::min(p.second, hi);
    if (!(p.first < p.second)) continue;
    double l = p.second - p.first;
    for (const auto& q : cut) l -= std::max(0.0, std::min(p.second, q.second) - std::max(p.first, q.first));
    len += l;
  }
  return len;
}

}  // namespace

double fluid_area_rows(const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<double>& R, const Solids& solids, double h, double y_anchor) {
  const int n = static_cast<int>(x.size());
  if (n == 0) return 0.0;
  if (!(h > 0.0)) throw std::invalid_argument("fluid_area_rows: h must be > 0");
  double ylo = INFINITY, yhi = -INFINITY;
  for (int i = 0; i < n; ++i) {
    ylo = std::min(ylo, y[i] - R[i]);
    yhi = std::max(yhi, y[i] + R[i]);
  }
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return y[a] - R[a] < y[b] - R[b]; });
  const long k0 = static_cast<long>(std::floor((ylo - y_anchor) / h)) - 1;
  const long k1 = static_cast<long>(std::ceil((yhi - y_anchor) / h)) + 1;
  std::vector<int> active;
  size_t next = 0;
  std::vector<std::pair<double, double>> iv;
  double total = 0.0;  // sum of row lengths (Kahan-free: rows are positive, ~1e4 terms)
  for (long k = k0; k <= k1; ++k) {
    const double yr = y_anchor + (static_cast<double>(k) + 0.5) * h;
    while (next < order.size() && y[order[next]] - R[order[next]] < yr) active.push_back(order[next++]);
    iv.clear();
    size_t keep = 0;
    for (size_t a = 0; a < active.size(); ++a) {
      const int i = active[a];
      const double dy = yr - y[i];
      if (dy >= R[i]) continue;  // passed: drop from the active set
      active[keep++] = i;
      const double c = std::sqrt(R[i] * R[i] - dy * dy);
      iv.push_back({x[i] - c, x[i] + c});
    }
    active.resize(keep);
    if (iv.empty()) continue;
    std::sort(iv.begin(), iv.end());
    total += row_fluid_length(iv, yr, solids);
  }
  return total * h;
}

double smoothed_W(double r, double R, double eps) {
  if (r >= R) return 0.0;
  if (r <= R - eps) return 1.0;
  const double t = (R - r) / eps;
  return t * t * (3.0 - 2.0 * t);
}

double smoothed_dWdr(double r, double R, double eps) {
  if (r >= R || r <= R - eps) return 0.0;
  const double t = (R - r) / eps;
  return -6.0 * t * (1.0 - t) / eps;
}

namespace {

struct GslFn {
  std::function<double(double)> f;
  static double call(double t, void* p) { return static_cast<GslFn*>(p)->f(t); }
};

class Workspace {
 public:
  explicit Workspace(size_t n) : w_(gsl_integration_workspace_alloc(n)), n_(n) {}
  ~Workspace() { gsl_integration_workspace_free(w_); }
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;
  gsl_integration_workspace* get() { return w_; }
  size_t size() const { return n_; }

 private:
  gsl_integration_workspace* w_;
  size_t n_;
};

}  // namespace

namespace {

// The integrand of gamma_ij with the smoothed kernel (component comp): the outer integral runs over
// r in the band (R_j - eps, R_j) of j, the inner one (inner(r)) over theta on the circle |x - x_j| = r,
// of W_i dW_j/dr e_r / Sigma^2 * r, in the fluid only, split where a kernel, wall or body edge
// crosses the circle.
struct GammaIntegrand {
  const World& w;
  int i, j, comp;
  double eps, rel_tol;
  const std::vector<int>& nb;  // kernels that can be non-zero in the band of j
  Workspace& ws;
  GammaQuad& out;
  std::vector<double> brk;

  double inner(double r) {
    const auto& [x, y, R, solids] = w;
    const Vec2 cj(x[j], y[j]);
    brk.clear();
    for (int k : nb) {
      if (k == j) continue;
      circle_circle(cj, r, Vec2(x[k], y[k]), R[k], brk);
      circle_circle(cj, r, Vec2(x[k], y[k]), R[k] - eps, brk);
    }
    for (const Wall& wl : solids.walls) circle_line(cj, r, wl.point, wl.normal, brk);
    for (const Disc& D : solids.discs) circle_circle(cj, r, D.centre, D.radius, brk);
    std::sort(brk.begin(), brk.end());
    std::vector<double> pts{0.0};
    for (double b : brk)
      if (b > pts.back()) pts.push_back(b);
    if (pts.back() < two_pi) pts.push_back(two_pi);
    const double dW = smoothed_dWdr(r, R[j], eps);
    GslFn fn{[&](double th) {
      const double cs = std::cos(th), sn = std::sin(th);
      const double px = cj.x() + r * cs, py = cj.y() + r * sn;
      if (!w.in_fluid(px, py)) return 0.0;
      double sigma = 0.0, wi = 0.0;
      for (int k : nb) {
        const double ex = px - x[k], ey = py - y[k];
        const double wk = smoothed_W(std::sqrt(ex * ex + ey * ey), R[k], eps);
        sigma += wk;
        if (k == i) wi = wk;
      }
      if (wi == 0.0) return 0.0;
      return wi * dW * (comp == 0 ? cs : sn) * r / (sigma * sigma);
    }};
    gsl_function g{&GslFn::call, &fn};
    double sum = 0.0;
    for (size_t q = 0; q + 1 < pts.size(); ++q) {
      double res = 0.0, err = 0.0;
      const int st = gsl_integration_qag(&g, pts[q], pts[q + 1], 1e-15 * R[j], rel_tol, ws.size(), GSL_INTEG_GAUSS21,
                                         ws.get(), &res, &err);
      if (st != GSL_SUCCESS) out.status = st;
      sum += res;
    }
    return sum;
  }
};

}  // namespace

GammaQuad gamma_smoothed(const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<double>& R, const Solids& solids, int i, int j, double eps,
                         double rel_tol) {
  const int n = static_cast<int>(x.size());
  if (i == j || i < 0 || j < 0 || i >= n || j >= n) throw std::invalid_argument("gamma_smoothed: bad pair");
  if (!(eps > 0.0) || eps >= R[j]) throw std::invalid_argument("gamma_smoothed: need 0 < eps < R_j");
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  const World w{x, y, R, solids};
  // kernels that can be non-zero in the band of j (i is among them whenever gamma_ij != 0)
  std::vector<int> nb;
  for (int k = 0; k < n; ++k) {
    const double ex = x[k] - x[j], ey = y[k] - y[j];
    if (k == j || std::sqrt(ex * ex + ey * ey) < R[k] + R[j]) nb.push_back(k);
  }
  GammaQuad out;
  Workspace w_outer(200), w_inner(200);
  for (int comp = 0; comp < 2; ++comp) {
    GammaIntegrand integrand{w, i, j, comp, eps, rel_tol, nb, w_inner, out, {}};
    GslFn fo{[&](double r) { return integrand.inner(r); }};
    gsl_function g{&GslFn::call, &fo};
    double res = 0.0, err = 0.0;
    const int st = gsl_integration_qag(&g, R[j] - eps, R[j], 1e-14 * R[j], 10.0 * rel_tol, w_outer.size(),
                                       GSL_INTEG_GAUSS21, w_outer.get(), &res, &err);
    if (st != GSL_SUCCESS) out.status = st;
    out.gamma[comp] = res;
  }
  gsl_set_error_handler(old);
  return out;
}

}  // namespace fvpm::verify::ref
