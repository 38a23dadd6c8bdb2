#pragma once
// The solids' term (walls and discs): the face functions, pure functions of one particle state
// and one solid face (no neighbour loops, no I/O, no threads); then the stage's wall term, the
// discs' equations of motion and the body time-step limit, with their scratch.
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
// Adhesion at a contact point P_f is surface tension's (surface_tension.hpp).
#include <vector>

#include "fvpm/flux.hpp"
#include "fvpm/hydrostatic.hpp"
#include "fvpm/solids.hpp"
#include "fvpm/stage.hpp"
#include "fvpm/surface_tension.hpp"
#include "fvpm/vec2.hpp"
#include "fvpm/viscous.hpp"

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

// Scratch of the solids' term.
struct WallWork {
  std::vector<Vec2> face_force;  // force on the particle through each solid face [N/m]
  std::vector<Vec2> body_force;  // fluid force on each disc [N/m] (with discs; the run's history reads it)
};

// Per solid face (i, b) (docs/method.md 2.3, 4.1): the pressure -p_b beta_ib from AUSM+-up against
// the mirror state, no mass flux (impermeable), the no-slip shear force when viscous, and the wall
// term beta_ib . (u_b - x_dot_i) of the corrected volume equation (docs/method.md 2.4). The force
// of each face is kept in work.face_force for the disc's reaction (body_rates).
void add_walls(const StageView& v, const AusmParams& ausm, const ViscousParams& viscous, WallWork& work, Rates& r);

// Rigid discs (docs/method.md 4.2): the fluid's force on each (the reaction of its faces, the
// hydrostatic pressure the gravity split took out of them, and the capillary forces at its contact
// points if contacts is given) into work.body_force, and the discs' rates in r.body: velocity, and
// for a disc with mass g + F / m.
void body_rates(const StageView& v, const GravityParams& gravity, const std::vector<ContactPoint>* contacts,
                WallWork& work, Rates& r);

// The fastest disc of ParticleState::body (4 numbers a disc: x, y, u, v) [m/s]; walls are fixed.
double max_body_speed(const std::vector<double>& body);

// A moving solid crosses at most cfl * dx per step: dt <= cfl dx / |V_body| [s]. The fluid's
// response is in the acoustic limit; this one keeps a body faster than the fluid can follow from
// passing through it between two geometry updates. +inf if no body moves.
double dt_body(double dx, double cfl, double body_speed);

}  // namespace fvpm
