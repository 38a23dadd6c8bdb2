#pragma once
// Surface tension, all of it: cohesion, adhesion at the contact points, the contact tangent and
// the capillary time-step limit.
// Cohesion (paper eqs. 13, 15; docs/method.md 9.1): at each free-surface vertex, where the exposed
// arcs of particles i and j meet, an equal and opposite force sigma along the common tangent of
// the two support circles. No curvature estimate.
// Adhesion (paper eqs. 16-17; docs/method.md 9.2 and [A7]): where a particle's exposed arc ends
// on a solid (contact point P_f), that particle's share of the vertex force at the arc's other end
// is replaced by eq. (17) (adhesion_force); the solid takes the difference.
#include <cstdint>
#include <vector>

#include "fvpm/geometry.hpp"
#include "fvpm/solids.hpp"
#include "fvpm/stage.hpp"

namespace fvpm {

// The term's parameter (scene [fluid] sigma); the equilibrium angles theta_e are the solids'.
struct SurfaceTensionParams {
  double sigma = 0.0;  // surface tension [N/m]; 0 disables the term
  bool enabled() const { return sigma > 0.0; }
};

// Unit direction of the cohesive force on i from the vertex P shared with j: the external common
// tangent of the circles (x_i, R_i), (x_j, R_j) on P's side; the centre line for equal radii.
Vec2 cohesion_direction(const Vec2& x_i, double R_i, const Vec2& x_j, double R_j, const Vec2& P);

// n_t of eq. (17): the unit tangent of the solid surface at the contact point P_f that points
// INTO THE LIQUID, i.e. from P_f toward the foot point of the contact particle's centre on the
// solid (docs/method.md 9.2). normal_at_Pf: unit solid normal at P_f (into the fluid).
Vec2 contact_tangent(const Vec2& P_f, const Vec2& normal_at_Pf, const Vec2& foot);

// Capillary force applied to a contact particle i for ONE free-surface vertex, paper eq. (17)
// in the reading of docs/method.md 9.2 (the only one that gives Young's equilibrium):
//   F_c = sigma t_ij, the cohesive force on i from the vertex at the other end of i's exposed
//         arc that ends on the solid at P_f;
//   cos theta_d = F_c . n_t / |F_c|   (dynamic angle between the cohesive force and the wall);
//   F_i = (|F_c| cos theta_d - sigma cos theta_e) n_t = (F_c . n_t - sigma cos theta_e) n_t.
// The wall-normal part of F_c is not applied to i (the wall balances it) and the adhesion
// sigma_SV - sigma_SL = sigma cos theta_e (eq. 16) pulls toward the vapour. With |F_c| = sigma:
// sigma (cos theta_d - cos theta_e) n_t, i.e. theta_d < theta_e (over-spread) pulls the contact
// line back into the liquid, theta_d > theta_e pushes it out, zero at theta_d = theta_e.
// The solid receives F_c - F_i (a dynamic disc feels it: walls.hpp body_rates). theta_e in degrees.
Vec2 adhesion_force(const Vec2& F_c, const Vec2& n_t, double sigma, double theta_e_deg);

// Adhesion at a contact point P_f on solid b, of the contact particle centred at x_i whose cohesion
// share there is F_c: n_t (contact_tangent, from the solid's normal at P_f and x_i's foot point) and
// the force of eq. (17) with the solid's theta_e. The one call the cohesion sweep makes per contact.
struct Adhesion {
  Vec2 n_t, F;
};
Adhesion adhesion_at(const Solids& solids, int b, const Vec2& P_f, const Vec2& x_i, const Vec2& F_c, double sigma);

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

// Scratch of the term, kept between stages so a warm step allocates nothing.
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
  // Output of the stage's term: the force on each particle [N/m]. The torque removal reads it
  // (cohesion is internal, angular_momentum.hpp), the disc reaction reads the contacts.
  std::vector<double> fx, fy;
};

// Surface-tension forces into fx, fy (added). Every free-surface vertex P(i, j) (seen from i's
// arc, from j's arc, or from both, which round-off may make disagree for sliver arcs) gets ONE
// pair force: +sigma t_ij on i and -sigma t_ij on j, so momentum is conserved exactly up to
// summation round-off. If the exposed arc of i that ends at P has its other end on solid b, i's
// share +sigma t_ij is replaced by adhesion_force(sigma t_ij, n_t, sigma, theta_e(b)) (and
// likewise for j); j's share is unchanged, so the fluid exchanges momentum with the solid.
// Serial, in a fixed order: the same bits for any thread count. Without solids no contact exists
// and this is pure cohesion. Uses work's sightings and contacts, not its fx, fy.
void add_surface_tension(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& R,
                         const Geometry& g, const Solids& solids, double sigma, SurfaceTensionWork& work,
                         std::vector<double>& fx, std::vector<double>& fy);

// Cohesion only (no solids): add_surface_tension with an empty Solids.
void add_cohesion(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& R,
                  const Geometry& g, double sigma, std::vector<double>& fx, std::vector<double>& fy);

// The stage's term: the forces of the stage into work.fx, work.fy and the momentum rates.
void add_surface_tension(const StageView& v, const SurfaceTensionParams& prm, SurfaceTensionWork& work, Rates& r);

// Capillary wave: dt <= sqrt(rho dx^3 / (2 pi sigma))  (Brackbill, Kothe & Zemach 1992) [s].
// +inf if sigma <= 0.
double dt_capillary(double rho, double dx, double sigma);

}  // namespace fvpm
