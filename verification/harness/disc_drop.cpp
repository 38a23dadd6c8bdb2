#include "harness/disc_drop.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "fvpm/contact_angle.hpp"
#include "fvpm/geometry.hpp"
#include "fvpm/mirror.hpp"
#include "fvpm/output.hpp"

namespace fvpm::verify {

namespace {

Solids just(const Disc& disc) {
  Solids s;
  s.discs.push_back(disc);
  return s;
}

double distance_to_surface(const Disc& d, const Vec2& p) { return (p - d.centre).norm() - d.radius; }

}  // namespace

double circle_contact_angle(const Vec2& c_d, double r, const Vec2& c_i, double rho) {
  const double D = (c_i - c_d).norm();
  if (!(D < r + rho && D > std::abs(r - rho))) return NAN;
  const double c = (r * r + rho * rho - D * D) / (2.0 * r * rho);
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

void write_disc_drop_cloud(const std::filesystem::path& path, const Disc& disc, double L, int L_over_dx, double rho0) {
  const double dx = L / L_over_dx, top = disc.centre.y() + disc.radius;
  ParticleState s;
  // Rows from the disc's top up to L above it, and down to where the disc falls away below the
  // square's base (its edge at x = L/2).
  const double drop = disc.radius - std::sqrt(std::max(0.0, disc.radius * disc.radius - 0.25 * L * L));
  const int j_min = -static_cast<int>(std::ceil(drop / dx)) - 1;
  for (int j = j_min; j < L_over_dx; ++j)
    for (int i = 0; i < L_over_dx; ++i) {
      const Vec2 p(disc.centre.x() + (i + 0.5) * dx - 0.5 * L, top + (j + 0.5) * dx);
      if (distance_to_surface(disc, p) < 0.5 * dx) continue;
      s.x.push_back(p.x());
      s.y.push_back(p.y());
    }
  s.R.assign(s.x.size(), dx);
  Geometry g;
  compute_geometry_with_ghosts(s, just(disc), SymmetryLines{}, g);
  std::string csv = "x,y,u,v,m,R\n";
  for (int k = 0; k < s.size(); ++k) csv += fmt::format("{},{},0,0,{},{}\n", s.x[k], s.y[k], rho0 * g.V[k], s.R[k]);
  write_file_atomic(path, csv);
}

DiscDropAngle measure_disc_drop_angle(const ParticleState& s, const Disc& disc, double exclusion) {
  Geometry g;
  compute_geometry_with_ghosts(s, just(disc), SymmetryLines{}, g);
  std::vector<Vec2> points;
  auto keep = [&](const Vec2& p) {
    if (distance_to_surface(disc, p) >= exclusion) points.push_back(p);
  };
  for (const ExposedArc& a : g.arcs) {
    // Both ends, as the flat-wall measurement takes them (fvpm/contact_angle.hpp): each vertex is
    // seen from its two arcs, so vertices and mid-points weigh as they do there.
    if (a.start.is_particle()) keep(a.point_a);
    if (a.end.is_particle()) keep(a.point_b);
    const double mid = 0.5 * (a.theta_a + a.theta_b);
    keep(Vec2(s.x[a.i], s.y[a.i]) + s.R[a.i] * Vec2(std::cos(mid), std::sin(mid)));
  }
  DiscDropAngle out;
  const CircleFit fit = fit_circle(points);
  out.fit_points = fit.points;
  if (!fit.ok) return out;
  out.R_c = fit.radius;
  out.centre = fit.centre;
  out.fit_rms = fit.rms;
  out.theta = circle_contact_angle(disc.centre, disc.radius, fit.centre, fit.radius);
  out.ok = std::isfinite(out.theta);
  return out;
}

}  // namespace fvpm::verify
