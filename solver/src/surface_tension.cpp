#include "fvpm/surface_tension.hpp"

#include <cmath>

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

void add_cohesion(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& R,
                  const Geometry& g, double sigma, std::vector<double>& fx, std::vector<double>& fy) {
  auto pair = [&](int i, const ArcEnd& end, const Vec2& P) {
    if (!end.is_particle()) return;
    const int j = end.who;
    const Vec2 f = 0.5 * sigma * cohesion_direction(Vec2(x[i], y[i]), R[i], Vec2(x[j], y[j]), R[j], P);
    fx[i] += f.x(); fy[i] += f.y();
    fx[j] -= f.x(); fy[j] -= f.y();
  };
  // Serial: the arc list is O(surface) and a fixed order keeps the sums reproducible.
  for (const ExposedArc& a : g.arcs) {
    pair(a.i, a.start, a.point_a);
    pair(a.i, a.end, a.point_b);
  }
}

}  // namespace fvpm
