#include "fvpm/diagnostics.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace fvpm {

// Serial sums in particle order: the same numbers for any thread count.
Diagnostics diagnose(const ParticleState& s, const StageWork& w, const PhysicsConfig& cfg,
                     const Solids* solids) {
  Diagnostics d;
  const int n = s.size();
  const auto& P = w.prim;
  double mx = 0, my = 0, psum = 0;
  for (int i = 0; i < n; ++i) {
    const double speed2 = P.u[i] * P.u[i] + P.v[i] * P.v[i];
    d.mass += s.m[i];
    d.KE += 0.5 * s.m[i] * speed2;
    d.max_speed = std::max(d.max_speed, std::sqrt(speed2));
    d.area += w.geo.V[i];
    d.momentum += Vec2(s.px[i], s.py[i]);
    mx += s.m[i] * s.x[i];
    my += s.m[i] * s.y[i];
    psum += P.p[i];
    d.n_free_surface += w.geo.free_surface[i];
  }
  d.Mach_max = d.max_speed / cfg.eos.c0;
  d.centroid = Vec2(mx / d.mass, my / d.mass);
  d.R_drop = std::sqrt(d.area / std::numbers::pi);
  d.p_mean = psum / n;
  double Ixx = 0, Iyy = 0, ksum = 0;
  for (int i = 0; i < n; ++i) {
    const double rx = s.x[i] - d.centroid.x(), ry = s.y[i] - d.centroid.y();
    d.angular_momentum += rx * s.py[i] - ry * s.px[i];
    Ixx += s.m[i] * rx * rx;
    Iyy += s.m[i] * ry * ry;
    if (w.geo.free_surface[i]) ksum += std::hypot(rx, ry);
    d.V_drift = std::max(d.V_drift, std::abs(s.V_evolved[i] - w.geo.V[i]) / w.geo.V[i]);
  }
  d.K_star = d.n_free_surface > 0 ? ksum / (d.n_free_surface * d.R_drop) : 0.0;
  d.D_moment = (Ixx + Iyy) > 0 ? (Ixx - Iyy) / (Ixx + Iyy) : 0.0;
  if (solids && !solids->empty()) {
    d.min_wall_distance = std::numeric_limits<double>::infinity();
    for (int b = 0; b < solids->count(); ++b)
      for (int i = 0; i < n; ++i)
        d.min_wall_distance = std::min(d.min_wall_distance, fluid_distance(*solids, b, Vec2(s.x[i], s.y[i])));
  }
  return d;
}

int solid_contacts(const Geometry& geo, int b, int n_real) {
  int n = 0;
  for (const ExposedArc& a : geo.arcs) {
    if (a.i >= n_real) continue;
    n += a.start.is_solid() && a.start.solid() == b;
    n += a.end.is_solid() && a.end.solid() == b;
  }
  return n;
}

}  // namespace fvpm
