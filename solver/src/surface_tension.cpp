// Surface tension: the cohesion sweep over the free-surface vertices with adhesion at the contact
// points (docs/method.md 9), the stage's term and its time-step limit.
#include "fvpm/surface_tension.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "fvpm/parallel.hpp"

namespace fvpm {

Vec2 cohesion_direction(const Vec2& x_i, double R_i, const Vec2& x_j, double R_j, const Vec2& P) {
  const Vec2 r = x_j - x_i;
  const double d = r.norm();
  const Vec2 e = r / d;
  if (R_i == R_j) return e;  // paper eq. (15): centre-to-centre
  Vec2 perp(-e.y(), e.x());
  if ((P - x_i).dot(perp) < 0.0) perp = -perp;
  const double s = (R_i - R_j) / d;
  return std::sqrt(std::max(0.0, 1.0 - s * s)) * e - s * perp;
}

Vec2 contact_tangent(const Vec2& P_f, const Vec2& normal_at_Pf, const Vec2& foot) {
  const Vec2 t(-normal_at_Pf.y(), normal_at_Pf.x());
  return (foot - P_f).dot(t) >= 0.0 ? t : Vec2(-t);
}

Vec2 adhesion_force(const Vec2& F_c, const Vec2& n_t, double sigma, double theta_e_deg) {
  const double cos_e = std::cos(theta_e_deg * (std::numbers::pi / 180.0));
  return (F_c.dot(n_t) - sigma * cos_e) * n_t;
}

Adhesion adhesion_at(const Solids& solids, int b, const Vec2& P_f, const Vec2& x_i, const Vec2& F_c, double sigma) {
  const Vec2 n_t = contact_tangent(P_f, solid_normal_at(solids, b, P_f), solid_foot(solids, b, x_i));
  return Adhesion{n_t, adhesion_force(F_c, n_t, sigma, solid_theta_e(solids, b))};
}

void add_surface_tension(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& R,
                         const Geometry& g, const Solids& solids, double sigma, SurfaceTensionWork& work,
                         std::vector<double>& fx, std::vector<double>& fy) {
  using Sighting = SurfaceTensionWork::Sighting;
  auto& sv = work.sightings;
  sv.clear();
  work.contacts.clear();
  // Each exposed-arc end on another particle's circle is a sighting of a vertex. The other end of
  // the same arc tells whether the owner is a contact particle for this vertex.
  auto sight = [&](int i, const ArcEnd& end, const Vec2& P, const ArcEnd& other, const Vec2& P_other) {
    if (!end.is_particle()) return;
    const int j = end.who;
    const int lo = std::min(i, j), hi = std::max(i, j);
    const Vec2 xlo(x[lo], y[lo]), xhi(x[hi], y[hi]);
    const int side = cross(xhi - xlo, P - xlo) >= 0.0 ? 1 : 0;
    sv.push_back({lo, hi, side, i, other.is_solid() ? other.solid() : -1, P, P_other});
  };
  for (const ExposedArc& a : g.arcs) {
    sight(a.i, a.start, a.point_a, a.end, a.point_b);
    sight(a.i, a.end, a.point_b, a.start, a.point_a);
  }
  // Group the sightings of one vertex; a fixed total order keeps the sums reproducible.
  std::sort(sv.begin(), sv.end(), [](const Sighting& a, const Sighting& b) {
    if (a.lo != b.lo) return a.lo < b.lo;
    if (a.hi != b.hi) return a.hi < b.hi;
    if (a.side != b.side) return a.side < b.side;
    return a.owner < b.owner;
  });
  for (std::size_t k = 0; k < sv.size();) {
    std::size_t e = k + 1;
    while (e < sv.size() && sv[e].lo == sv[k].lo && sv[e].hi == sv[k].hi && sv[e].side == sv[k].side) ++e;
    const int lo = sv[k].lo, hi = sv[k].hi;
    const Vec2 xlo(x[lo], y[lo]), xhi(x[hi], y[hi]);
    const Vec2 F = sigma * cohesion_direction(xlo, R[lo], xhi, R[hi], sv[k].P);  // on lo, toward hi
    Vec2 F_lo = F, F_hi = -F;
    for (std::size_t q = k; q < e; ++q) {
      const Sighting& s = sv[q];
      if (s.solid < 0) continue;
      // Contact particle: its share of this vertex becomes eq. (17).
      const bool is_lo = s.owner == lo;
      const Vec2 xo = is_lo ? xlo : xhi;
      ContactPoint c;
      c.i = s.owner;
      c.j = is_lo ? hi : lo;
      c.solid = s.solid;
      c.P_f = s.P_f;
      c.F_c = is_lo ? F : Vec2(-F);
      const Adhesion a = adhesion_at(solids, s.solid, s.P_f, xo, c.F_c, sigma);
      c.n_t = a.n_t;
      c.F = a.F;
      const double Fn = c.F_c.norm();
      c.cos_theta_d = Fn > 0 ? c.F_c.dot(c.n_t) / Fn : 0.0;
      (is_lo ? F_lo : F_hi) = c.F;
      work.contacts.push_back(c);
    }
    fx[lo] += F_lo.x(); fy[lo] += F_lo.y();
    fx[hi] += F_hi.x(); fy[hi] += F_hi.y();
    k = e;
  }
}

void add_cohesion(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& R,
                  const Geometry& g, double sigma, std::vector<double>& fx, std::vector<double>& fy) {
  SurfaceTensionWork work;
  add_surface_tension(x, y, R, g, Solids{}, sigma, work, fx, fy);
}

void add_surface_tension(const StageView& v, const SurfaceTensionParams& prm, SurfaceTensionWork& work, Rates& r) {
  const int n = v.size();
  work.fx.assign(n, 0.0);
  work.fy.assign(n, 0.0);
  add_surface_tension(v.s.x, v.s.y, v.s.R, v.geo, v.solids, prm.sigma, work, work.fx, work.fy);
  parallel_for(n, [&](int i) {
    r.px[i] += work.fx[i];
    r.py[i] += work.fy[i];
  });
}

double dt_capillary(double rho, double dx, double sigma) {
  if (!(sigma > 0.0)) return std::numeric_limits<double>::infinity();
  return std::sqrt(rho * dx * dx * dx / (2.0 * std::numbers::pi * sigma));
}

}  // namespace fvpm
