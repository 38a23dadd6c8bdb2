#include "fvpm/diagnostics.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace fvpm {

namespace {

// The sums about the origin: over the real particles and their reported images (mirror.hpp).
void first_moments(const ParticleState& s, const StageWork& w, const SymmetryLines& lines,
                   const std::vector<Reflection>& images, Diagnostics& d) {
  const auto& P = w.prim;
  double mx = 0, my = 0, psum = 0;
  for (int i = 0; i < s.size(); ++i)
    for (Reflection r : images) {
      const double speed2 = P.u[i] * P.u[i] + P.v[i] * P.v[i];
      d.mass += s.m[i];
      d.KE += 0.5 * s.m[i] * speed2;
      d.max_speed = std::max(d.max_speed, std::sqrt(speed2));
      d.area += w.geo.V[i];
      d.momentum += reflect_vector(r, s.px[i], s.py[i]);
      mx += s.m[i] * lines.reflect_x(r, s.x[i]);
      my += s.m[i] * lines.reflect_y(r, s.y[i]);
      psum += P.p[i];
      d.n_free_surface += w.geo.free_surface[i];
    }
  d.centroid = Vec2(mx / d.mass, my / d.mass);
  d.p_mean = psum / (s.size() * static_cast<double>(images.size()));
}

// The sums about the centroid, the radius of the area and the volume drift.
void second_moments(const ParticleState& s, const StageWork& w, const SymmetryLines& lines,
                    const std::vector<Reflection>& images, Diagnostics& d) {
  double Ixx = 0, Iyy = 0, ksum = 0;
  for (int i = 0; i < s.size(); ++i)
    for (Reflection r : images) {
      const double rx = lines.reflect_x(r, s.x[i]) - d.centroid.x(), ry = lines.reflect_y(r, s.y[i]) - d.centroid.y();
      const Vec2 p = reflect_vector(r, s.px[i], s.py[i]);
      d.angular_momentum += rx * p.y() - ry * p.x();
      Ixx += s.m[i] * rx * rx;
      Iyy += s.m[i] * ry * ry;
      if (w.geo.free_surface[i]) ksum += std::hypot(rx, ry);
      d.V_drift = std::max(d.V_drift, std::abs(s.V_evolved[i] - w.geo.V[i]) / w.geo.V[i]);
    }
  d.K_star = d.n_free_surface > 0 ? ksum / (d.n_free_surface * d.R_drop) : 0.0;
  d.D_moment = (Ixx + Iyy) > 0 ? (Ixx - Iyy) / (Ixx + Iyy) : 0.0;
}

}  // namespace

// Serial sums in particle order: the same numbers for any thread count.
Diagnostics diagnose(const ParticleState& s, const StageWork& w, const PhysicsConfig& cfg,
                     const Solids* solids) {
  Diagnostics d;
  const std::vector<Reflection> images = reported_images(cfg.mirror);
  first_moments(s, w, cfg.mirror, images, d);
  d.Mach_max = d.max_speed / cfg.eos.c0;
  d.R_drop = std::sqrt(d.area / std::numbers::pi);
  second_moments(s, w, cfg.mirror, images, d);
  if (solids && !solids->empty()) {
    d.min_wall_distance = std::numeric_limits<double>::infinity();
    for (int b = 0; b < solids->count(); ++b)
      for (int i = 0; i < s.size(); ++i)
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
