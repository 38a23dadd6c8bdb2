#pragma once
// AUSM+-up inviscid interface flux for a MOVING interface, barotropic (mass + momentum only).
//
// Sources (docs/method.md section 5): M.-S. Liou, "A sequel to AUSM, Part II: AUSM+-up for all speeds",
// JCP 214 (2006) 137-170, eqs. 18-24 (split Mach/pressure polynomials), 70-76 (low-Mach scaling
// f_a, pressure diffusion M_p, velocity diffusion p_u, alpha, beta); the same formulas as SU2
// (CUpwAUSMPLUSUP_Flow, ausm_slau.cpp) and eilmer3 (ausm_plus_up.cxx).
// Interface sound speed a_1/2 = (a_L + a_R)/2 (eilmer3 / Liou below eq. 69: the critical-sound-speed
// form, eqs. 28-30, needs an ideal-gas energy equation and does not apply to Tait).
//
// Moving frame (docs/method.md 5.1): q = u.n - w, with w the interface normal speed (docs/method.md 2.3).
// Mach numbers use q; p_u uses (u_R - u_L).n, which is frame independent (docs/method.md 5.4).
// Flux per unit interface length in direction n (docs/method.md 5.3):
//     mass     = mdot_1/2
//     momentum = mdot_1/2 u_up + p_1/2 n,    u_up = u_L if M_1/2 > 0 else u_R   (absolute velocity)
//
// Properties (tested in verification/unit/test_flux.cpp):
//  * EXACT antisymmetry: ausm_plus_up_flux(L,R,n,w) == -ausm_plus_up_flux(R,L,-n,-w) bit for bit.
//    Achieved by construction: M4-(M) := -M4+(-M), P5-(M) := P5+(-M) (identities of Liou eqs. 18-24)
//    and every sum/product evaluated in an order that the swap maps onto itself.
//  * Equal states moving with the interface (u.n == w exactly): mass == 0 and momentum == p n exactly.
//  * Galilean invariance (u -> u + U, w -> w + U.n): to round-off only (q = u.n - w is rounded).
//  * |M_L|, |M_R| >= 1, same sign: pure upwind (M_p and p_u vanish since Mbar^2 >= 1).
// The ill-conditioned-pair split of docs/method.md 5.4 is the caller's job; so is the choice of reconstructed
// (L, R) states and the wall mirror state of docs/method.md 4.1.
// The flux functions are pure: no allocation, no I/O, no threads. The stage's pressure term built
// on them, add_inviscid, and its time-step limit, acoustic_dt, follow at the end.
#include <vector>

#include "fvpm/stage.hpp"
#include "fvpm/vec2.hpp"

namespace fvpm {

// Primitive state on one side of an interface (SI: kg/m^3, m/s, Pa, m/s).
struct FaceState {
    double rho;  // density
    Vec2 u;      // absolute velocity
    double p;    // pressure
    double c;    // sound speed
};

// AUSM+-up parameters, Liou 2006 defaults (SU2 and eilmer3 use the same). M_inf must be > 0
// (f_a -> 0 makes M_p blow up in quiescent flow, docs/method.md 5.4).
struct AusmParams {
    double M_inf = 0.05;   // reference (cut-off) Mach number [-]
    double K_p = 0.25;     // pressure-diffusion coefficient in M_p (eq. 73) [-]
    double K_u = 0.75;     // velocity-diffusion coefficient in p_u (eq. 75) [-]
    double sigma_p = 1.0;  // sigma in M_p (eq. 73) [-]
};

// Intermediate interface values (exposed for tests and diagnostics).
struct AusmInterface {
    double mdot;    // interface mass flux [kg/(m^2 s)] (~ rho q)                   (eq. 74)
    double p_half;  // interface pressure [Pa]                                   (eq. 75)
    double M_half;  // interface Mach number [-]                                 (eq. 73 + 74)
    double a_half;  // interface sound speed [m/s]
};

// Flux per unit interface length through the interface with unit normal n (L -> R).
struct InterfaceFlux {
    double mass;    // [kg/(m^2 s)] = mdot (~ rho (u.n - w)); times |beta| [m] gives kg/(m s)
    Vec2 momentum;  // [Pa]: mdot u_up + p_half n
};

// Split polynomials, Liou 2006 eqs. 18-24 (M1, M2, M4, P5). beta = 1/8, alpha from eq. 76.
double ausm_m4_plus(double M, double beta);
double ausm_m4_minus(double M, double beta);   // == -ausm_m4_plus(-M, beta) exactly
double ausm_p5_plus(double M, double alpha);
double ausm_p5_minus(double M, double alpha);  // == ausm_p5_plus(-M, alpha) exactly

// Interface values for states L, R, unit normal n (from L to R), interface normal speed w [m/s].
AusmInterface ausm_plus_up_interface(const FaceState& L, const FaceState& R, const Vec2& n, double w,
                                     const AusmParams& prm = {});

// Moving-interface flux F.n - U w of docs/method.md 5.3 (d(V U)_L/dt -= |beta| * flux).
InterfaceFlux ausm_plus_up_flux(const FaceState& L, const FaceState& R, const Vec2& n, double w,
                                const AusmParams& prm = {});

// Scratch of add_inviscid: A |beta_ij| times the AUSM+-up flux (mass, momentum x, y) of each pair,
// computed once, in the slot of the lower index; the other particle reads it negated (the flux is
// exactly antisymmetric).
struct InviscidWork {
  struct PairFlux { double m = 0, px = 0, py = 0; };
  std::vector<PairFlux> pair_flux;
};

// Interparticle AUSM+-up fluxes and the moving-interface remainder into the mass and momentum
// rates; the volume rate of the corrected eq. (11) (docs/method.md 2.3, 2.4, 5). Always on.
void add_inviscid(const StageView& v, const AusmParams& prm, InviscidWork& work, Rates& r);

// Finite-volume acoustic limit dt <= cfl V_i / sum_j |beta_ij| (c_i + |u_i|), the sum over the
// interparticle and solid faces, over the real particles (docs/method.md 8.3); +inf without faces.
double acoustic_dt(const StageView& v, double cfl);

}  // namespace fvpm
