// Contact-angle measurement (docs/method.md 9.3): circle fit to the free surface, cap cross-checks.
#include "fvpm/contact_angle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Dense>

namespace fvpm {
namespace {
constexpr double deg = 180.0 / std::numbers::pi;
}

CircleFit fit_circle(const std::vector<Vec2>& pts) {
  CircleFit f;
  const int n = static_cast<int>(pts.size());
  f.points = n;
  if (n < 3) return f;
  Vec2 m(0, 0);
  for (const Vec2& p : pts) m += p;
  m /= n;
  // Kasa: |u|^2 = a u_x + b u_y + c about the mean m (centring keeps the system well conditioned).
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd rhs(n);
  for (int k = 0; k < n; ++k) {
    const Vec2 u = pts[k] - m;
    A(k, 0) = u.x();
    A(k, 1) = u.y();
    A(k, 2) = 1.0;
    rhs(k) = u.squaredNorm();
  }
  const auto qr = A.colPivHouseholderQr();
  if (qr.rank() < 3) return f;
  const Eigen::Vector3d s = qr.solve(rhs);
  Vec2 c(0.5 * s(0), 0.5 * s(1));
  double r2 = s(2) + c.squaredNorm();
  if (!(r2 > 0)) return f;
  double r = std::sqrt(r2);
  // Gauss-Newton on the geometric residuals, in the centred frame.
  Eigen::MatrixXd J(n, 3);
  Eigen::VectorXd res(n);
  for (int it = 0; it < 50; ++it) {
    for (int k = 0; k < n; ++k) {
      const Vec2 d = pts[k] - m - c;
      const double dn = d.norm();
      if (!(dn > 0)) return f;
      J(k, 0) = -d.x() / dn;
      J(k, 1) = -d.y() / dn;
      J(k, 2) = -1.0;
      res(k) = dn - r;
    }
    const Eigen::Vector3d step = J.colPivHouseholderQr().solve(-res);
    c += Vec2(step(0), step(1));
    r += step(2);
    if (step.norm() <= 1e-14 * r) break;
  }
  double ss = 0;
  for (const Vec2& p : pts) {
    const double e = (p - m - c).norm() - r;
    ss += e * e;
  }
  f.centre = m + c;
  f.radius = r;
  f.rms = std::sqrt(ss / n);
  f.ok = std::isfinite(r) && r > 0;
  return f;
}

double cap_angle_from_area(double area, double radius) {
  const double target = area / (radius * radius);
  if (!(target >= 0.0 && target <= std::numbers::pi)) return std::numeric_limits<double>::quiet_NaN();
  double lo = 0.0, hi = std::numbers::pi;
  for (int k = 0; k < 200 && hi - lo > 1e-15; ++k) {
    const double mid = 0.5 * (lo + hi);
    (mid - std::sin(mid) * std::cos(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

ContactAngle measure_contact_angle(const std::vector<double>& x, const std::vector<double>& y,
                                   const std::vector<double>& R, const std::vector<double>& V,
                                   const Geometry& g, const Solids& solids, int wall,
                                   const std::vector<ContactPoint>& contacts, double exclusion,
                                   const SymmetryLines& mirror) {
  ContactAngle out;
  if (wall < 0 || wall >= static_cast<int>(solids.walls.size())) return out;
  const Wall& w = solids.walls[wall];
  const Vec2 N = w.normal, T(N.y(), -N.x()), P0 = w.point;
  const double phi_N = std::atan2(N.y(), N.x());
  const double two_pi = 2.0 * std::numbers::pi;
  std::vector<Vec2> pts;
  double h = -std::numeric_limits<double>::infinity();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  auto height = [&](const Vec2& p) { return (p - P0).dot(N); };
  // A point and, with a mirror line, its image: the whole drop's points.
  auto with_image = [&](const Vec2& p, auto&& use) {
    use(p);
    if (mirror.enabled) use(Vec2(mirror.reflect_x(across_x, p.x()), p.y()));
  };
  auto take = [&](const Vec2& p) { with_image(p, [&](const Vec2& q) { if (height(q) >= exclusion) pts.push_back(q); }); };
  auto contact = [&](const ArcEnd& e, const Vec2& p) {
    if (!e.is_solid() || e.solid() != wall) return;
    with_image(p, [&](const Vec2& q) {
      const double t = (q - P0).dot(T);
      lo = std::min(lo, t);
      hi = std::max(hi, t);
      ++out.contact_points;
    });
  };
  const int n_real = static_cast<int>(x.size());  // the geometry may also hold mirror ghosts (mirror.hpp)
  for (const ExposedArc& a : g.arcs) {
    if (a.i >= n_real) continue;
    const Vec2 c(x[a.i], y[a.i]);
    if (a.start.is_particle()) take(a.point_a);
    if (a.end.is_particle()) take(a.point_b);
    const double tm = 0.5 * (a.theta_a + a.theta_b);
    take(c + R[a.i] * Vec2(std::cos(tm), std::sin(tm)));
    contact(a.start, a.point_a);
    contact(a.end, a.point_b);
    // Highest point of the arc: its top if the arc contains direction N, else an end point.
    double phi = phi_N - a.theta_a;
    phi -= two_pi * std::floor(phi / two_pi);
    const double top = a.theta_a + phi <= a.theta_b ? height(c) + R[a.i] : std::max(height(a.point_a), height(a.point_b));
    h = std::max(h, top);
  }
  double area = 0;
  for (int i = 0; i < n_real; ++i) area += V[i];
  if (mirror.enabled) area *= 2.0;
  const CircleFit fit = fit_circle(pts);
  out.fit_points = fit.points;
  if (!fit.ok || out.contact_points < 2) return out;
  out.R_c = fit.radius;
  out.y_c = (fit.centre - P0).dot(N);
  out.t_c = (fit.centre - P0).dot(T);
  out.fit_rms = fit.rms;
  out.theta = std::acos(std::clamp(-out.y_c / out.R_c, -1.0, 1.0)) * deg;
  out.height = h;
  out.base_lo = lo;
  out.base_hi = hi;
  out.base = hi - lo;
  out.base_mid = 0.5 * (lo + hi);
  out.theta_hb = 2.0 * std::atan(2.0 * h / out.base) * deg;
  out.theta_area = cap_angle_from_area(area, out.R_c) * deg;
  double sum = 0;
  int nc = 0;
  for (const ContactPoint& cp : contacts)
    if (cp.solid == wall && cp.i < n_real) {
      sum += std::acos(std::clamp(cp.cos_theta_d, -1.0, 1.0)) * deg;
      ++nc;
    }
  out.theta_d = nc > 0 ? sum / nc : 0.0;
  out.ok = true;
  return out;
}

}  // namespace fvpm
