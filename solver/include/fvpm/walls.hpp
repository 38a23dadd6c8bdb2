#pragma once
// Wall (solid boundary) terms of the FVPM system, as pure functions of one particle state and one
// solid face: no neighbour loops, no I/O, no threads.
//
// Impermeable wall b moving with surface velocity u_b (docs/method.md 2.3, 4.1), no ghost particles:
//   mass       0
//   momentum   - p_b beta_ib  (+ the no-slip shear force of viscous.hpp wall_traction when mu > 0)
//   p_b        AUSM+-up interface pressure between the particle state L and its MIRROR state
//              R = (rho_i, u_i - 2((u_i - u_b).n) n, p_i, c_i), n = beta_ib/|beta_ib| (into the
//              solid), interface speed w = u_b . n.
// The mirror makes the relative normal velocities equal and opposite (q_R = -q_L up to one
// rounding), so AUSM+-up's mass flux vanishes (M4+(M) + M4-(-M) = 0, M_p = 0 at equal pressures)
// and p_b = 2 P5+(M_L) p_i + p_u ~ p_i + K_u f_a rho c q at low Mach, q = (u_i - u_b).n
// (docs/method.md 4.1): a particle moving into the wall is pushed back. The mass term is NOT
// taken from AUSM (it would be round-off, not zero): impermeability is exact by construction.
//
// Adhesion at a contact point P_f (paper eqs. 16-17, docs/method.md 9.2 and [A7]); see adhesion_force.
#include "fvpm/flux.hpp"
#include "fvpm/solids.hpp"
#include "fvpm/vec2.hpp"

namespace fvpm {

// Mirror state of s across a wall with unit normal n moving with velocity u_wall (docs/method.md 4.1):
// same density, pressure and sound speed; the velocity relative to the wall reflected in the wall.
FaceState wall_mirror_state(const FaceState& s, const Vec2& n, const Vec2& u_wall);

// AUSM+-up between a particle and its mirror through a wall face with area vector beta_ib
// (|beta_ib| > 0, pointing out of the fluid).
struct WallPressure {
  double p_b = 0;   // interface (wall) pressure [Pa]
  double mdot = 0;  // AUSM+-up mass flux through the face [kg/(m^2 s)]: round-off; never applied
};
WallPressure wall_pressure(const FaceState& s, const Vec2& beta_ib, const Vec2& u_wall,
                           const AusmParams& prm = {});

// Momentum rate on the particle from the wall pressure [N/m]: - p_b beta_ib.
Vec2 wall_pressure_force(const FaceState& s, const Vec2& beta_ib, const Vec2& u_wall,
                         const AusmParams& prm = {});

// Transport-velocity correction near a wall (a departure from purely Lagrangian transport; see
// verification/cases/contact_angle/README.md). The particle velocity u_i is the average over a control
// volume of size ~dx, so near a wall it keeps a normal component that a fluid parcel would lose,
// and with FVPM's moving control volumes nothing stops the centre: the fluid leaves through the
// moving interfaces and the particle density (hence p) barely rises. The particle is therefore
// transported with x_dot_i = u_i + delta, delta = delta_n N, chosen so that its approach speed
// relative to the wall is scaled by s / layer inside the layer s < layer:
//     (x_dot - u_b) . N = (s / layer) q  if q = (u_i - u_b) . N < 0,   else unchanged,
// so a centre approaches the wall at most exponentially and never reaches it. Receding particles
// and particles at rest are not touched (delta = 0 at rest: equilibria are unchanged). The
// correction is normal to the wall only: the contact line moves with the fluid along the wall,
// so the work of the adhesion force matches the change of wall energy. For a free-surface
// particle the free-surface term of eq. (5), rho (u - x_dot) . E_i, is then not exactly zero; it
// is left out (mass stays exactly conserved; the mismatch is delta_n E_i . N at contact particles
// during approach only). N: unit wall normal into the fluid; s: distance of x_i from the wall.
// floor > 0 (with particle shifting, shifting.hpp): the scale is (s - floor) / (layer - floor),
// clipped at 0, so a centre that the flow keeps pressing on the wall stops at the floor instead of
// creeping toward s = 0 (seen at a spreading contact line); floor = 0 is the scale s / layer.
Vec2 wall_approach_correction(const Vec2& u_i, const Vec2& u_b, const Vec2& N, double s, double layer,
                              double floor = 0.0);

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
// The solid receives F_c - F_i (a dynamic disc feels it: Physics::body_rates). theta_e in degrees.
Vec2 adhesion_force(const Vec2& F_c, const Vec2& n_t, double sigma, double theta_e_deg);

// Adhesion at a contact point P_f on solid b, of the contact particle centred at x_i whose cohesion
// share there is F_c: n_t (contact_tangent, from the solid's normal at P_f and x_i's foot point) and
// the force of eq. (17) with the solid's theta_e. The one call the cohesion sweep makes per contact.
struct Adhesion {
  Vec2 n_t, F;
};
Adhesion adhesion_at(const Solids& solids, int b, const Vec2& P_f, const Vec2& x_i, const Vec2& F_c, double sigma);

}  // namespace fvpm
