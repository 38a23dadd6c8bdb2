#pragma once
// Quasi-static 2-D reference models for the cylinder-impact case (docs/method.md 10, after Vella &
// Metcalfe 2007): a horizontal cylinder falls onto a liquid bath at Froude number F and either
// floats or breaks through the interface.
//
// Units: lengths in l_c = sqrt(sigma / (rho g)), forces per unit length in sigma, time in
// sqrt(l_c / g), F = U / sqrt(g l_c), W = pi R^2 D (weight per unit length / sigma), D = rho_s / rho.
// The mass per unit length is then W, so the kinetic energy at impact is 1/2 W F^2 (units sigma l_c).
//
// All three models are quasi-static: the meniscus is the static 2-D Laplace-Young profile at every
// instant, with no added mass, no dissipation and no contact-angle hysteresis. They bracket the
// physics rather than reproduce it; the FVPM comparison must use the same R and theta.
#include <limits>
#include <vector>

namespace fvpm::verify {

// ---- Point load (R -> 0), docs/method.md 10.3 ----
// Z = depth of the contact point below the undisturbed level; the meniscus force is
// f(Z) = 2 Z (1 - Z^2/4)^(1/2) (peak 2 at Z = sqrt 2, zero again at Z = 2, where the meniscus fails).

// Unstable equilibrium f(Z_u) = W on the falling branch: Z_u^2 = 2 + sqrt(4 - W^2), 0 <= W <= 2.
double point_load_unstable_depth(double W);

// Energy barrier between the impact (Z = 0) and Z_u: (8/3) [1 - (1 - Z_u^2/4)^(3/2)] - W Z_u.
double point_load_barrier(double W);

// Weight above which the barrier is <= 0, i.e. the body sinks even when released at rest
// (1.3625..., found by root finding; below the static limit W = 2).
double point_load_sinking_weight();

// Critical impact Froude number: 1/2 W F_c^2 = barrier. 0 when the barrier is <= 0 (W >= the sinking
// weight, including W > 2 where no equilibrium exists). Requires W > 0.
double critical_froude_point_load(double W);

// Leading terms for W -> 0: sqrt(16 / (3 W) - 4).
double point_load_small_W(double W);

// Upper bound on the critical F of a point body (R -> 0, no pressure on the body) whose meniscus
// pulls with its largest force, 2 sigma, from first touch: decelerated by at most (2 sigma - W) / m,
// the body travels at least W F^2 / (2 (2 - W)) l_c and sinks once that exceeds the sink depth
// d_s = 2 sin(theta / 2) l_c (the contact line at the top): F_c <= sqrt(2 d_s (2 - W) / W), 0 for
// W >= 2. A quasi-static meniscus pulls less at every depth, so every model above lies below it.
double full_pull_froude_bound(double W, double theta_rad);

// Time-dependent point-load model W Z'' = W - f(Z), Z(0) = 0, Z'(0) = F, integrated with GSL's
// rk8pd. Sinking: once Z passes Z_u moving down it cannot return; the integration stops when the
// meniscus fails at Z = 2. Floating: the first turning point (Z' = 0) is reached before Z_u; without
// dissipation the body then oscillates for ever, so the trajectory continues to t_max (above Z = 0
// the formula is continued as written, i.e. the model is only meaningful for Z >= 0).
struct PointLoadOptions {
  double t_max = 50.0;    // stop here if the body has not sunk
  double dt_out = 0.01;   // sampling interval of the stored trajectory
  double eps_rel = 1e-10, eps_abs = 1e-12;
};

struct PointLoadTrajectory {
  bool sinks = false;
  double t_turn = -1;   // time of the first turning point (floats), -1 if none
  double t_unstable = -1;  // time Z first exceeds Z_u (sinks), -1 if never
  double t_fail = -1;   // time Z reaches 2 (meniscus failure), -1 if never
  double Z_max = 0;     // deepest contact point reached
  std::vector<double> t, Z, Zdot;  // samples every dt_out, plus the final state
};

PointLoadTrajectory integrate_point_load(double W, double F, const PointLoadOptions& options = {});

// ---- Finite R, fixed contact angle theta, docs/method.md 10.4 ----
// State parametrised by beta = angular position of the contact line from the bottom of the
// cylinder; alpha = theta + beta - pi is the interface inclination at the contact line (> 0 for a
// depressed meniscus), Z_cl = 2 sin(alpha/2) the contact-line depth, Z_c = Z_cl - R cos beta the depth
// of the centre. The vertical force (surface tension + hydrostatic pressure on the wetted part) is
// F(beta) = 2 sin alpha + 2 R sin beta Z_cl + R^2 (beta - sin beta cos beta).
double fixed_angle_centre_depth(double beta, double R, double theta_rad);
double fixed_angle_force(double beta, double R, double theta_rad);

// Work the liquid does on the body along the fixed-angle path from first touch (Z_c = -R) to centre
// depth Z_c: int F dZ_c. 0 above first touch; Z_c must not lie below the menisci-meet state
// (beta = pi). Compared with the FVPM runs' own int F dZ_c (verification/cases/vella_impact/
// README.md "Where the impact energy goes"): the model's energy budget is
// 1/2 W F^2 = this - W (Z_c + R) + 1/2 W V^2.
double fixed_angle_work(double Z_c, double R, double theta_rad);

// How the body gets from first touch (Z_c = -R, cylinder bottom at the undisturbed level) onto the
// fixed-angle path. Both start with kinetic energy 1/2 W F^2 at Z_c = -R.
enum class ImpactStart {
  // The equilibrium family itself from Z_c = -R: beta slightly below pi - theta, slightly raised
  // meniscus (alpha < 0, the liquid pulls the body down). Default: the contact angle is theta all the
  // way, as the model assumes.
  first_touch,
  // The interface stays flat while the contact line slides from the bottom (beta = 0) to the
  // flat-interface state beta = pi - theta (Z_c = R cos theta); only the hydrostatic pressure on the
  // wetted segment acts meanwhile, then the fixed-angle path follows. This is the common
  // construction of the model (docs/method.md 10.4, note) and of the table in test_vella_model.cpp
  // (apparent contact angle pi - beta > theta during the first phase).
  flat_until_contact_angle,
};

// Critical impact Froude number of the fixed-angle model (criterion in vella_model.cpp): 0 if the
// body cannot be held at all. theta = pi with R -> 0 is the point load. Assumes the body sinks once the menisci meet over its top (beta = pi),
// which holds for D > 1. Requires 0 < theta <= pi, and R > 0 unless theta = pi.
// bath_width: the bath's full width L_b [l_c]. By Keller's theorem the liquid displaced by body
// and menisci is F / (rho g), so the level rises by F / L_b and the body's depth below the initial
// level is the fixed-angle depth less F / L_b (docs/method.md 10.4); infinity: an infinite bath.
double critical_froude_fixed_angle(double W, double R, double theta_rad,
                                   ImpactStart start = ImpactStart::first_touch,
                                   double bath_width = std::numeric_limits<double>::infinity());

// Finite bath of full width L_b: the centre depth below the initial level at state beta,
// fixed_angle_centre_depth - fixed_angle_force / L_b; and the static force at centre depth Z_c
// below the initial level (first touch to menisci meet), the slow push's quasi-static limit.
double fixed_angle_datum_depth(double beta, double R, double theta_rad, double bath_width);
double fixed_angle_force_at_depth(double Z_c, double R, double theta_rad, double bath_width);

// ---- Static floating, docs/method.md 10.5 ----
// Weight supported with the contact line at psi (same balance as fixed_angle_force with beta = psi).
double static_W(double psi, double R, double theta_rad);

// Largest weight that can float: max of static_W over psi in [max(0, pi - theta), pi] (0 <= alpha <= pi
// holds there for 0 < theta <= pi). Stability of the equilibrium is not checked.
double static_W_max(double R, double theta_rad);

}  // namespace fvpm::verify
