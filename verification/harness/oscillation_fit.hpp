#pragma once
// Period and damping of an oscillating history, and the linear theory they are compared with
// (the rayleigh case, docs/method.md 11).
//
// fit_damped_sinusoid: least-squares fit of y(t) = c + A exp(-lambda (t - t0)) cos(omega (t - t0) + phi)
// with GSL's trust-region nonlinear least squares (gsl_multifit_nlinear, Levenberg-Marquardt steps).
// The starting point does not come from raw peaks alone: the period is the median spacing of the
// crossings of the mean (with hysteresis, so noise does not add crossings), the damping is a line
// fit of log |y - c| at the extremes between crossings, and (c, A, phi) then follow from a linear
// least-squares fit for each omega on a grid around the crossing estimate, keeping the best omega.
// Standard errors are the square roots of the diagonal of (J^T J)^-1 s^2, s^2 = SSR / (n - p): the
// residual variance stands in for the (unknown) measurement noise. They assume independent residuals;
// a smooth systematic misfit (higher harmonics of a finite-amplitude oscillation) is treated as noise.
#include <complex>
#include <string>
#include <vector>

namespace fvpm::verify {

struct OscillationFitOptions {
  // Known standard deviation of each sample; > 0 only changes chi2_reduced (SSR / (dof sigma^2)).
  double sigma_y = 0.0;
  int max_iterations = 500;
  // Hysteresis of the crossing detector: the larger of hysteresis_noise x the noise level (estimated
  // from the second differences) and hysteresis x max |y - mean|.
  double hysteresis_noise = 4.0;
  double hysteresis = 0.01;
  // Fit refused (ok = false) below this coefficient of determination 1 - SSR / SST.
  double min_r_squared = 0.5;
  // Add a sixth parameter B: y = c + exp(-lambda (t - t0)) (A cos(omega (t - t0) + phi) + B). For a
  // second-order measure such as K* ~ K_0 + b eps(t)^2, whose mean follows the decaying envelope
  // (B = A for a pure squared sinusoid; omega and lambda are then twice those of eps).
  bool baseline_decay = false;
};

struct OscillationFit {
  bool ok = false;
  std::string message;  // why not ok; "converged" (and the GSL stop reason) when ok
  double t0 = 0;        // time origin of the model (the first sample)
  double c = 0, A = 0, lambda = 0, omega = 0, phi = 0;                 // A > 0, phi in (-pi, pi]
  double c_err = 0, A_err = 0, lambda_err = 0, omega_err = 0, phi_err = 0;
  double B = 0, B_err = 0;      // baseline_decay only
  double T = 0, T_err = 0;      // period 2 pi / omega and its standard error
  double chi2_reduced = 0;      // SSR / (n - p), p = 5 (6 with B), divided by sigma_y^2 when sigma_y > 0
  double rms_residual = 0;      // sqrt(SSR / n)
  double r_squared = 0;         // 1 - SSR / SST
  double T_guess = 0, lambda_guess = 0;  // the starting point (crossings / extremes)
  int n_points = 0, n_crossings = 0, iterations = 0;
  // The model at time t.
  double operator()(double t) const;
};

OscillationFit fit_damped_sinusoid(const std::vector<double>& t, const std::vector<double>& y,
                                   const OscillationFitOptions& options = {});

// ---- Linear theory of the mode-n shape oscillation of a 2-D (cylindrical) drop in vacuum ----
// Time unit t_c = sqrt(rho R^3 / sigma); inviscid incompressible: omega t_c = sqrt(n (n^2 - 1)).

// Viscous incompressible drop: the eigenvalue s t_c (Re < 0 decay, Im the damped frequency) of the
// exact linear problem u = grad phi + curl(psi e_z), phi = A r^n cos n theta, psi = B I_n(q r) sin n theta,
// q^2 = s / nu, with zero shear stress, the normal-stress balance with surface tension and the kinematic
// condition at r = R. Oh_R = mu / sqrt(rho sigma R). Small Oh_R: s t_c = -2 n (n - 1) Oh_R + i omega,
// i.e. the irrotational (Lamb-type) rate 2 n (n - 1) nu / R^2. Throws if the root finder fails or the
// mode is overdamped (the oscillatory root is not found).
std::complex<double> drop_mode_viscous(int n, double Oh_R);

// Inviscid weakly compressible drop (acoustic potential, phi = A J_n(k r) cos n theta, k = omega / c):
// omega^2 = omega_0^2 x J_n'(x) / (n J_n(x)), x = omega R / c. Returns omega / omega_0 for
// M = omega_0 R / c; ~ 1 - M^2 / (4 n (n + 1)) for small M.
double drop_mode_compressible_ratio(int n, double M);

}  // namespace fvpm::verify
