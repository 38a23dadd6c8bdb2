// Wall pressure (mirror-state AUSM+-up) and contact-point adhesion; docs/method.md 4.1 and 9.2.
#include "fvpm/walls.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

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

}  // namespace fvpm
