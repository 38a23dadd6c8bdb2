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

// Solids are numbered walls first, then discs: solid id b in [0, walls.size() + discs.size()).
struct Solids {
  std::vector<Wall> walls;
  std::vector<Disc> discs;
  int count() const { return static_cast<int>(walls.size() + discs.size()); }
  bool empty() const { return walls.empty() && discs.empty(); }
};

// Signed distance of x from the solid surface, positive in the fluid.
double fluid_distance(const Solids& s, int b, const Vec2& x);


}  // namespace fvpm
