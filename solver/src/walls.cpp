// Wall pressure (mirror-state AUSM+-up) and the wall-approach correction; docs/method.md 4.1.
#include "fvpm/walls.hpp"

#include <algorithm>
#include <cmath>

namespace fvpm {

FaceState wall_mirror_state(const FaceState& s, const Vec2& n, const Vec2& u_wall) {
  const double qn = (s.u - u_wall).dot(n);
  return FaceState{s.rho, s.u - (2.0 * qn) * n, s.p, s.c};
}

WallPressure wall_pressure(const FaceState& s, const Vec2& beta_ib, const Vec2& u_wall, const AusmParams& prm) {
  const Vec2 n = beta_ib / beta_ib.norm();
  const AusmInterface f = ausm_plus_up_interface(s, wall_mirror_state(s, n, u_wall), n, u_wall.dot(n), prm);
  return WallPressure{f.p_half, f.mdot};
}

Vec2 wall_pressure_force(const FaceState& s, const Vec2& beta_ib, const Vec2& u_wall, const AusmParams& prm) {
  return -wall_pressure(s, beta_ib, u_wall, prm).p_b * beta_ib;
}

Vec2 wall_approach_correction(const Vec2& u_i, const Vec2& u_b, const Vec2& N, double s, double layer, double floor) {
  const double q = (u_i - u_b).dot(N);
  if (!(q < 0.0) || !(s < layer)) return Vec2(0, 0);
  const double scale = std::max(0.0, (s - floor) / (layer - floor));
  return ((scale - 1.0) * q) * N;  // > 0 along N: the normal speed to add
}

}  // namespace fvpm
