#pragma once
// The linear, inviscid, deep-liquid response of a free surface to a line load (docs/method.md
// 10.8): the dynamic reference for prescribed-speed pushes of a small cylinder, whose excess over
// the static meniscus force vanishes as the speed does.
//
// Units as vella_model.hpp: lengths in l_c, time in sqrt(l_c / g), forces per unit length in
// sigma. Dispersion omega^2 = k + k^3. A line load P(t) at x = 0 depresses the surface there by
// Z(t) = int_0^t K(t - s) P(s) ds, with the step response
//   M(s) = int_0^s K = (1/pi) int_0^inf (1 - cos(omega(k) s)) / (1 + k^2) dk,   M(0) = 0, M(inf) = 1/2,
// so a load held long enough gives the static P = 2 Z.
#include <vector>

namespace fvpm::verify {

// Wavenumber of angular frequency omega >= 0: the real root of k^3 + k = omega^2.
double line_load_wavenumber(double omega);

// The step response M(s), s >= 0 (GSL QAWF on the frequency integral). Throws std::runtime_error
// when the quadrature does not converge.
double line_load_step_response(double s);

// The load P(t_n) that pushes the contact point down at constant speed U, Z(t) = U t, on
// t_n = n dt, n = 1..steps (first-kind Volterra equation, P piecewise constant on each interval,
// collocated at its end). Requires U > 0, dt > 0, steps >= 1.
std::vector<double> line_load_push(double U, double dt, int steps);

// The vertical meniscus force of a load P with the slope saturated: 2 sin(atan(P / 2)), which is
// P at small P and at most 2 (the largest capillary pull).
double saturated_line_force(double P);

// The saturated force at contact depth Z of a push at speed U, with `steps` intervals up to Z.
double line_load_push_force(double U, double Z, int steps = 800);

// The line load coupled to a falling body (docs/method.md 10.8): a body of weight W (per unit
// length, in sigma) that touches the surface at speed F [sqrt(g l_c)] and obeys W Z'' = W - F(P),
// F the saturated force. It sinks when its contact depth reaches sink_depth, floats when it stops
// above it. Informative only: the saturation and the sink depth are imposed, not derived.
struct LineLoadImpact {
  bool sinks = false;
  double max_depth = 0, t_decided = 0;  // deepest contact depth and when the outcome was known
};
LineLoadImpact line_load_impact(double W, double F, double sink_depth, double dt = 2e-3, double t_max = 20.0);

// The critical F of line_load_impact by bisection to a relative width `tol`. Throws
// std::runtime_error if no bracket is found below F = 50.
double line_load_critical_froude(double W, double sink_depth, double tol = 1e-3, double dt = 2e-3, double t_max = 20.0);

}  // namespace fvpm::verify
