#include "fvpm/hydrostatic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fvpm {

Hydrostatic::Hydrostatic(const TaitEOS& eos, const Vec2& g, double datum)
    : eos_(eos), g_(g), g_norm_(g.norm()), datum_(datum) {
  if (g_norm_ > 0.0) g_hat_ = g / g_norm_;
}

double Hydrostatic::pressure(const Vec2& x) const {
  if (!enabled()) return 0.0;
  const double B = eos_.stiffness(), gam = eos_.gamma;
  const double s = eos_.rho0 * g_norm_ * depth(x) / B;  // tiny for a weakly compressible liquid
  if (gam == 1.0) return B * std::expm1(s);
  const double a = (gam - 1.0) / gam;
  const double base = 1.0 + a * s;
  // Far above the datum the reference has no liquid: the Tait floor p = -B (rho = 0).
  if (!(base > 0.0)) return -B;
  return B * std::expm1(std::log(base) / a);
}

double Hydrostatic::density(const Vec2& x) const {
  return enabled() ? eos_.density(pressure(x)) : eos_.rho0;
}

// p_h(xc + R n) ~ p_h(xc) + rho_h(xc) g . (R n):  R p_h int n dphi + rho_h R^2 (int n n^T dphi) g.
Vec2 Hydrostatic::arc_force(const Vec2& xc, double R, double a, double b) const {
  if (!enabled()) return Vec2(0, 0);
  const double ph = pressure(xc), rh = eos_.density(ph);
  const double s2 = 0.25 * (std::sin(2.0 * b) - std::sin(2.0 * a));
  const double cc = 0.5 * (b - a) + s2, ss = 0.5 * (b - a) - s2;
  const double sc = 0.5 * (std::sin(b) * std::sin(b) - std::sin(a) * std::sin(a));
  const Vec2 n_int(std::sin(b) - std::sin(a), std::cos(a) - std::cos(b));
  const Vec2 Mg(cc * g_.x() + sc * g_.y(), sc * g_.x() + ss * g_.y());
  return (R * ph) * n_int + (rh * R * R) * Mg;
}

double balanced_datum(const TaitEOS& eos, const Vec2& g, const std::vector<double>& x,
                      const std::vector<double>& y, const std::vector<double>& R,
                      const std::vector<ExposedArc>& arcs) {
  const double gn = g.norm();
  if (!(gn > 0.0) || x.empty()) return 0.0;
  const Vec2 gh = g / gn;
  double top = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < x.size(); ++i) top = std::min(top, gh.dot(Vec2(x[i], y[i])));
  if (arcs.empty()) return top;
  auto net = [&](double datum) {
    const Hydrostatic h(eos, g, datum);
    double f = 0;
    for (const ExposedArc& a : arcs) f += gh.dot(h.arc_force(Vec2(x[a.i], y[a.i]), R[a.i], a.theta_a, a.theta_b));
    return f;
  };
  double d0 = top, d1 = top - R[arcs.front().i];
  double f0 = net(d0), f1 = net(d1);
  for (int it = 0; it < 20 && f1 != f0 && f1 != 0.0; ++it) {
    const double d2 = d1 - f1 * (d1 - d0) / (f1 - f0);
    d0 = d1; f0 = f1;
    d1 = d2; f1 = net(d1);
  }
  return d1;
}

}  // namespace fvpm
