#pragma once
// Solid boundaries seen by the geometry: planar walls (half-planes) and rigid discs.
#include <string>
#include <vector>

#include "fvpm/vec2.hpp"

namespace fvpm {

// How a wall treats the fluid's tangential velocity: no_slip has the wall shear stress of
// viscous.hpp and a no-slip ghost point in the velocity gradient; free_slip has no shear stress and
// the particle's mirror image as the gradient's ghost point.
enum class WallKind { no_slip, free_slip };

// Half-plane wall: the solid is {x : (x - point) . normal < 0}; `normal` is the unit normal
// pointing INTO the fluid.
struct Wall {
  Vec2 point{0.0, 0.0};
  Vec2 normal{0.0, 1.0};
  double theta_e = 90.0;  // equilibrium contact angle through the liquid [deg]
  Vec2 velocity{0.0, 0.0};
  WallKind kind = WallKind::no_slip;
  bool slip() const { return kind == WallKind::free_slip; }
};

// Rigid disc, fluid outside (the cylinder of the impact case, docs/method.md 4.2).
struct Disc {
  Vec2 centre{0.0, 0.0};
  double radius = 0.0;
  double theta_e = 90.0;  // [deg]
  Vec2 velocity{0.0, 0.0};
  // Mass per unit depth [kg/m]. 0: the disc moves with its prescribed velocity; > 0: by its
  // equation of motion under gravity and the fluid forces, integrated with the fluid.
  double mass = 0.0;
  bool vertical_only = true;  // dynamic disc: translation along y only (symmetric impact)
  bool dynamic() const { return mass > 0.0; }
};

// The solid view: every query about solid b goes through it, so that only this file knows how
// the ids are laid out (walls first, then discs: b in [0, walls.size() + discs.size())).
struct Solids {
  std::vector<Wall> walls;
  std::vector<Disc> discs;
  int count() const { return static_cast<int>(walls.size() + discs.size()); }
  bool empty() const { return walls.empty() && discs.empty(); }
  // Solid b as a wall or as a disc; nullptr when it is the other kind.
  const Wall* wall_at(int b) const { return b < nwalls() ? &walls[b] : nullptr; }
  const Disc* disc_at(int b) const { return b < nwalls() ? nullptr : &discs[b - nwalls()]; }
  // Index of solid b among the discs (-1 for a wall), and the solid id of disc k.
  int disc_index(int b) const { return b < nwalls() ? -1 : b - nwalls(); }
  int disc_solid(int k) const { return nwalls() + k; }

 private:
  int nwalls() const { return static_cast<int>(walls.size()); }
};

// Signed distance of x from the solid surface, positive in the fluid.
double fluid_distance(const Solids& s, int b, const Vec2& x);

// Unit normal of solid b's surface at a surface point P, pointing INTO the fluid.
Vec2 solid_normal_at(const Solids& solids, int b, const Vec2& P);

// Nearest point of solid b's surface to x (the foot point).
Vec2 solid_foot(const Solids& solids, int b, const Vec2& x);

// Velocity of solid b's surface (translation only: walls and non-rotating discs) [m/s].
Vec2 solid_velocity(const Solids& solids, int b);

// True for a free-slip or symmetry wall: no shear stress (discs are no-slip).
bool solid_slips(const Solids& solids, int b);

// Equilibrium contact angle of solid b [deg].
double solid_theta_e(const Solids& solids, int b);

// The first centre that is not strictly in the fluid: the first solid with one, and on it the
// lowest particle index (as a serial scan, on any number of threads). solid = -1: none.
struct CentreInSolid {
  int solid = -1, particle = -1;
};
CentreInSolid first_centre_in_solid(const Solids& solids, const std::vector<double>& x, const std::vector<double>& y);


}  // namespace fvpm
