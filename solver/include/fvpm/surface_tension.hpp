#pragma once
// Cohesion (paper eqs. 13, 15; docs/method.md 9.1): at each free-surface vertex, where the exposed
// arcs of particles i and j meet, an equal and opposite force sigma along the common tangent of
// the two support circles. No curvature estimate.
// Adhesion (paper eqs. 16-17; docs/method.md 9.2): where a particle's exposed arc ends on a solid
// (contact point P_f), that particle's share of the vertex force at the arc's other end is
// replaced by eq. (17) (walls.hpp adhesion_force); the solid takes the difference.
#include <cstdint>
#include <vector>

#include "fvpm/geometry.hpp"
#include "fvpm/solids.hpp"

namespace fvpm {

// Unit direction of the cohesive force on i from the vertex P shared with j: the external common
// tangent of the circles (x_i, R_i), (x_j, R_j) on P's side; the centre line for equal radii.
Vec2 cohesion_direction(const Vec2& x_i, double R_i, const Vec2& x_j, double R_j, const Vec2& P);

// One contact point P_f: particle i's exposed arc runs from the vertex it shares with j to the
// solid surface at P_f.
struct ContactPoint {
  std::int32_t i = -1, j = -1, solid = -1;
  Vec2 P_f{0, 0};        // the contact point on the solid surface
  Vec2 n_t{0, 0};        // unit solid tangent at P_f pointing into the liquid (eq. 17)
  Vec2 F_c{0, 0};        // cohesive force on i from the vertex with j: sigma t_ij [N/m]
  Vec2 F{0, 0};          // force actually applied to i (eq. 17) [N/m]
  double cos_theta_d = 0;  // F_c . n_t / |F_c| (the paper's dynamic angle)
};

// Scratch space of add_surface_tension, kept between stages so a warm step allocates nothing.
struct SurfaceTensionWork {
  struct Sighting {
    std::int32_t lo, hi;     // the vertex's particle pair, lo < hi
    std::int32_t side;       // which of the two circle intersections: sign of (x_hi - x_lo) x (P - x_lo)
    std::int32_t owner;      // the particle whose exposed arc ends at this vertex
    std::int32_t solid;      // >= 0: the other end of owner's arc lies on this solid (a contact point)
    Vec2 P, P_f;             // the vertex; the contact point (if solid >= 0)
  };
  std::vector<Sighting> sightings;
  std::vector<ContactPoint> contacts;  // output: every contact point of the last call
};

// Surface-tension forces into fx, fy (added). Every free-surface vertex P(i, j) (seen from i's
// arc, from j's arc, or from both, which round-off may make disagree for sliver arcs) gets ONE
// pair force: +sigma t_ij on i and -sigma t_ij on j, so momentum is conserved exactly up to
// summation round-off. If the exposed arc of i that ends at P has its other end on solid b, i's
// share +sigma t_ij is replaced by adhesion_force(sigma t_ij, n_t, sigma, theta_e(b)) (and
// likewise for j); j's share is unchanged, so the fluid exchanges momentum with the solid.
// Serial, in a fixed order: the same bits for any thread count. Without solids no contact exists
// and this is pure cohesion.
void add_surface_tension(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& R,
                         const Geometry& g, const Solids& solids, double sigma, SurfaceTensionWork& work,
                         std::vector<double>& fx, std::vector<double>& fy);

// Cohesion only (no solids): add_surface_tension with an empty Solids.
void add_cohesion(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& R,
                  const Geometry& g, double sigma, std::vector<double>& fx, std::vector<double>& fy);

}  // namespace fvpm
