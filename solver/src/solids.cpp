// The solid view (solids.hpp): the only place that dispatches on the kind of a solid id.
#include "fvpm/solids.hpp"

#include <algorithm>

#include "fvpm/parallel.hpp"

namespace fvpm {

double fluid_distance(const Solids& s, int b, const Vec2& x) {
  if (const Wall* w = s.wall_at(b)) return (x - w->point).dot(w->normal);
  const Disc& d = *s.disc_at(b);
  return (x - d.centre).norm() - d.radius;
}

Vec2 solid_normal_at(const Solids& solids, int b, const Vec2& P) {
  if (const Wall* w = solids.wall_at(b)) return w->normal;
  return (P - solids.disc_at(b)->centre).normalized();
}

Vec2 solid_foot(const Solids& solids, int b, const Vec2& x) {
  if (const Wall* w = solids.wall_at(b)) return x - (x - w->point).dot(w->normal) * w->normal;
  const Disc& d = *solids.disc_at(b);
  return d.centre + d.radius * (x - d.centre).normalized();
}

Vec2 solid_velocity(const Solids& solids, int b) {
  const Wall* w = solids.wall_at(b);
  return w ? w->velocity : solids.disc_at(b)->velocity;
}

bool solid_slips(const Solids& solids, int b) {
  const Wall* w = solids.wall_at(b);
  return w && w->slip();
}

double solid_theta_e(const Solids& solids, int b) {
  const Wall* w = solids.wall_at(b);
  return w ? w->theta_e : solids.disc_at(b)->theta_e;
}

CentreInSolid first_centre_in_solid(const Solids& solids, const std::vector<double>& x, const std::vector<double>& y) {
  const int n = static_cast<int>(x.size());
  for (int b = 0; b < solids.count(); ++b) {
    const int first = parallel_first(n, [&](int i) { return !(fluid_distance(solids, b, Vec2(x[i], y[i])) > 0.0); });
    if (first < n) return CentreInSolid{b, first};
  }
  return CentreInSolid{};
}

}  // namespace fvpm
