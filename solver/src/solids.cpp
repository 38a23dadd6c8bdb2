#include "fvpm/solids.hpp"

namespace fvpm {

double fluid_distance(const Solids& s, int b, const Vec2& x) {
  const int nw = static_cast<int>(s.walls.size());
  if (b < nw) return (x - s.walls[b].point).dot(s.walls[b].normal);
  const Disc& d = s.discs[b - nw];
  return (x - d.centre).norm() - d.radius;
}

}  // namespace fvpm
