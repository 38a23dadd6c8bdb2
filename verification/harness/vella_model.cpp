#include "harness/vella_model.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_min.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_roots.h>

#include "harness/gsl_guard.hpp"

namespace fvpm::verify {

namespace {

constexpr double kPi = std::numbers::pi;


void check(int status, const char* what) {
  if (status != GSL_SUCCESS) throw std::runtime_error(std::string("vella_model: ") + what + ": " + gsl_strerror(status));
}

using Fn = std::function<double(double)>;

double call_fn(double x, void* params) { return (*static_cast<const Fn*>(params))(x); }

// Root of f on [lo, hi], f(lo) and f(hi) of opposite signs (or one of them zero).
double brent_root(const Fn& f, double lo, double hi) {
  const double flo = f(lo), fhi = f(hi);
  if (flo == 0) return lo;
  if (fhi == 0) return hi;
  if ((flo > 0) == (fhi > 0)) throw std::runtime_error("vella_model: root not bracketed");
  gsl_function gf{&call_fn, const_cast<Fn*>(&f)};
  gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  check(gsl_root_fsolver_set(s, &gf, lo, hi), "root bracket");
  int status = GSL_CONTINUE;
  for (int it = 0; it < 200 && status == GSL_CONTINUE; ++it) {
    status = gsl_root_fsolver_iterate(s);
    if (status != GSL_SUCCESS) break;
    status = gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 1e-15, 1e-14);
  }
  const double x = gsl_root_fsolver_root(s);
  gsl_root_fsolver_free(s);
  check(status, "root finding");
  return x;
}

// Integral of f over [a, b] (adaptive Gauss-Kronrod with extrapolation; the integrands are smooth).
double integrate(const Fn& f, double a, double b) {
  if (a == b) return 0.0;
  gsl_function gf{&call_fn, const_cast<Fn*>(&f)};
  gsl_integration_workspace* w = gsl_integration_workspace_alloc(1000);
  double result = 0, abserr = 0;
  const int status = gsl_integration_qags(&gf, a, b, 1e-13, 1e-11, 1000, w, &result, &abserr);
  gsl_integration_workspace_free(w);
  check(status, "quadrature");
  return result;
}

// Meniscus force of the point load; 0 beyond Z = 2, where the meniscus has failed.
double point_load_force(double Z) {
  const double q = 1.0 - 0.25 * Z * Z;
  return q > 0 ? 2.0 * Z * std::sqrt(q) : 0.0;
}

// ---- point-load ODE: y = (Z, Z') ----
struct OdeParams {
  double W;
};

int point_load_rhs(double, const double y[], double dydt[], void* params) {
  const double W = static_cast<const OdeParams*>(params)->W;
  dydt[0] = y[1];
  dydt[1] = 1.0 - point_load_force(y[0]) / W;
  return GSL_SUCCESS;
}

// rk8pd driver: advances (t, y) to t1, or re-integrates from a saved state to locate events.
class PointLoadOde {
 public:
  PointLoadOde(double W, const PointLoadOptions& o) : params_{W}, sys_{&point_load_rhs, nullptr, 2, &params_} {
    driver_ = gsl_odeiv2_driver_alloc_y_new(&sys_, gsl_odeiv2_step_rk8pd, std::min(1e-3, o.dt_out), o.eps_abs,
                                            o.eps_rel);
  }
  ~PointLoadOde() { gsl_odeiv2_driver_free(driver_); }
  PointLoadOde(const PointLoadOde&) = delete;
  PointLoadOde& operator=(const PointLoadOde&) = delete;

  void advance(double& t, double y[2], double t1) {
    if (t1 > t) check(gsl_odeiv2_driver_apply(driver_, &t, t1, y), "ode step");
  }
  // State at t1 > t0 from (t0, y0), leaving the caller's state alone.
  void state_at(double t0, const double y0[2], double t1, double y[2]) {
    y[0] = y0[0];
    y[1] = y0[1];
    check(gsl_odeiv2_driver_reset(driver_), "ode reset");
    advance(t0, y, t1);
    check(gsl_odeiv2_driver_reset(driver_), "ode reset");
  }

 private:
  OdeParams params_;
  gsl_odeiv2_system sys_;
  gsl_odeiv2_driver* driver_ = nullptr;
};

// Time in (t0, t1] at which component k of the state crosses level, given that it does so between
// the states y0 (at t0) and y1 (at t1).
double crossing_time(PointLoadOde& ode, double t0, const double y0[2], double t1, const double y1[2], int k,
                     double level) {
  if (y1[k] == level) return t1;
  const Fn f = [&](double t) {
    double y[2];
    ode.state_at(t0, y0, t, y);
    return y[k] - level;
  };
  return brent_root(f, t0, t1);
}

// ---- fixed-angle model ----
double alpha_of(double beta, double theta) { return theta + beta - kPi; }

// dZ_c/dbeta = cos(alpha/2) + R sin beta (> 0: the depth increases monotonically along the path).
double centre_depth_rate(double beta, double R, double theta) {
  return std::cos(0.5 * alpha_of(beta, theta)) + R * std::sin(beta);
}

// dF/dbeta of fixed_angle_force (d alpha / d beta = 1, d Z_cl / d beta = cos(alpha/2)).
double force_rate(double beta, double R, double theta) {
  const double a = alpha_of(beta, theta), Zcl = 2.0 * std::sin(0.5 * a);
  return 2.0 * std::cos(a) + 2.0 * R * (std::cos(beta) * Zcl + std::sin(beta) * std::cos(0.5 * a)) +
         2.0 * R * R * std::sin(beta) * std::sin(beta);
}

// beta of the first-touch state Z_c = -R. Z_c(0) = -2 cos(theta/2) - R <= -R and
// Z_c(pi - theta) = R cos theta >= -R, and Z_c increases with beta.
double first_touch_beta(double R, double theta) {
  return brent_root([&](double b) { return fixed_angle_centre_depth(b, R, theta) + R; }, 0.0, kPi - theta);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Point load

double point_load_unstable_depth(double W) {
  if (W < 0 || W > 2) throw std::invalid_argument("point_load_unstable_depth: need 0 <= W <= 2");
  return std::sqrt(2.0 + std::sqrt(4.0 - W * W));
}

// Energy of the point load: 1/2 W Z'^2 = 1/2 W F^2 + W Z - int_0^Z f, and
// int_0^Z 2 z (1 - z^2/4)^(1/2) dz = (8/3) [1 - (1 - Z^2/4)^(3/2)]. The potential has its maximum on
// [0, 2] at Z_u, so reaching Z_u needs 1/2 W F^2 > barrier.
double point_load_barrier(double W) {
  const double Zu = point_load_unstable_depth(W);
  const double q = std::max(0.0, 1.0 - 0.25 * Zu * Zu);
  return 8.0 / 3.0 * (1.0 - q * std::sqrt(q)) - W * Zu;
}

// The barrier is 8/3 at W = 0 and (8/3)(1 - 2^(-3/2)) - 2 sqrt 2 = -1.10 at W = 2: one root between.
double point_load_sinking_weight() {
  GslHandlerOff off;
  static const double W = brent_root([](double w) { return point_load_barrier(w); }, 0.0, 2.0);
  return W;
}

double critical_froude_point_load(double W) {
  if (!(W > 0)) throw std::invalid_argument("critical_froude_point_load: need W > 0");
  if (W >= 2) return 0.0;
  const double barrier = point_load_barrier(W);
  return barrier > 0 ? std::sqrt(2.0 * barrier / W) : 0.0;
}

double point_load_small_W(double W) { return std::sqrt(16.0 / (3.0 * W) - 4.0); }

double full_pull_froude_bound(double W, double theta_rad) {
  if (!(W > 0)) throw std::invalid_argument("full_pull_froude_bound: need W > 0");
  if (W >= 2) return 0.0;
  const double d_s = 2.0 * std::sin(0.5 * theta_rad);
  return std::sqrt(2.0 * d_s * (2.0 - W) / W);
}

PointLoadTrajectory integrate_point_load(double W, double F, const PointLoadOptions& options) {
  if (!(W > 0) || !(options.dt_out > 0) || !(options.t_max > 0))
    throw std::invalid_argument("integrate_point_load: need W, dt_out, t_max > 0");
  GslHandlerOff off;
  PointLoadOde ode(W, options);
  // No equilibrium for W > 2: every downward motion ends in failure.
  const double Zu = W <= 2 ? point_load_unstable_depth(W) : 0.0;

  PointLoadTrajectory out;
  double t = 0, y[2] = {0.0, F};
  auto record = [&] {
    out.t.push_back(t);
    out.Z.push_back(y[0]);
    out.Zdot.push_back(y[1]);
    out.Z_max = std::max(out.Z_max, y[0]);
  };
  record();
  if (W > 2) {
    out.sinks = true;
    out.t_unstable = 0;
  }
  while (t < options.t_max && out.t_fail < 0) {
    const double t0 = t, y0[2] = {y[0], y[1]};
    ode.advance(t, y, std::min(options.t_max, t0 + options.dt_out));
    // Events are located by re-integrating from the previous sample (Brent on the crossing time).
    if (!out.sinks && out.t_turn < 0 && y0[0] < Zu && y[0] >= Zu && y[1] > 0) {
      out.sinks = true;
      out.t_unstable = crossing_time(ode, t0, y0, t, y, 0, Zu);
    }
    if (out.t_turn < 0 && !out.sinks && y0[1] > 0 && y[1] <= 0) {
      out.t_turn = crossing_time(ode, t0, y0, t, y, 1, 0.0);
      double yt[2];
      ode.state_at(t0, y0, out.t_turn, yt);
      out.Z_max = std::max(out.Z_max, yt[0]);
    }
    if (y[0] >= 2.0) {
      out.t_fail = crossing_time(ode, t0, y0, t, y, 0, 2.0);
      ode.state_at(t0, y0, out.t_fail, y);
      t = out.t_fail;
    }
    record();
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Fixed contact angle

double fixed_angle_centre_depth(double beta, double R, double theta_rad) {
  return 2.0 * std::sin(0.5 * alpha_of(beta, theta_rad)) - R * std::cos(beta);
}

double fixed_angle_force(double beta, double R, double theta_rad) {
  const double a = alpha_of(beta, theta_rad);
  const double Zcl = 2.0 * std::sin(0.5 * a);
  return 2.0 * std::sin(a) + 2.0 * R * std::sin(beta) * Zcl + R * R * (beta - std::sin(beta) * std::cos(beta));
}

double fixed_angle_datum_depth(double beta, double R, double theta_rad, double bath_width) {
  return fixed_angle_centre_depth(beta, R, theta_rad) - fixed_angle_force(beta, R, theta_rad) / bath_width;
}

double fixed_angle_force_at_depth(double Z_c, double R, double theta_rad, double bath_width) {
  if (!(R > 0) || !(theta_rad > 0) || theta_rad > kPi || !(bath_width > 0))
    throw std::invalid_argument("fixed_angle_force_at_depth: need R > 0, 0 < theta <= pi, bath_width > 0");
  GslHandlerOff off;
  const double b0 = first_touch_beta(R, theta_rad);
  const Fn depth = [&](double b) { return fixed_angle_datum_depth(b, R, theta_rad, bath_width) - Z_c; };
  if (!(depth(b0) <= 0.0) || !(depth(kPi) >= 0.0))
    throw std::invalid_argument("fixed_angle_force_at_depth: depth outside first touch .. menisci meet");
  // The datum depth rises monotonically along the path while L_b exceeds max F'/(dZ_c/dbeta),
  // which holds by a wide margin for the baths used (L_b >= 4); a grid finds the first crossing.
  constexpr int kGrid = 2000;
  double b_prev = b0;
  for (int i = 1; i <= kGrid; ++i) {
    const double b = b0 + (kPi - b0) * i / kGrid;
    if (depth(b) >= 0.0) return fixed_angle_force(brent_root(depth, b_prev, b), R, theta_rad);
    b_prev = b;
  }
  return fixed_angle_force(kPi, R, theta_rad);
}

double fixed_angle_work(double Z_c, double R, double theta_rad) {
  if (!(R > 0) || !(theta_rad > 0) || theta_rad > kPi) throw std::invalid_argument("fixed_angle_work: need R > 0, 0 < theta <= pi");
  if (Z_c <= -R) return 0.0;
  if (Z_c > fixed_angle_centre_depth(kPi, R, theta_rad))
    throw std::invalid_argument("fixed_angle_work: depth below the menisci-meet state");
  GslHandlerOff off;
  const double b0 = first_touch_beta(R, theta_rad);
  const double b1 = brent_root([&](double b) { return fixed_angle_centre_depth(b, R, theta_rad) - Z_c; }, b0, kPi);
  return integrate([&](double b) { return fixed_angle_force(b, R, theta_rad) * centre_depth_rate(b, R, theta_rad); }, b0, b1);
}

// Criterion. Along the quasi-static path the kinetic energy is
//   1/2 W V^2 = 1/2 W F^2 - G,   G(Z_c) = int_{-R}^{Z_c} (F - W) dZ_c,
// G = net work done against the body since first touch (resisting force minus gravity). The body
// passes a state only if V^2 > 0 all the way there, i.e. 1/2 W F^2 > G at every earlier state; where
// V first vanishes G is increasing (F > W), so the body is pushed back and floats. It sinks when it
// reaches beta = pi (menisci meet), hence
//   1/2 W F_c^2 = max(0, max of G over the path up to beta = pi).
// On each segment, parametrised by beta with dZ_c = (dZ_c/dbeta) dbeta, the maxima of G are at the
// segment's end or where F - W changes sign from + to - (an unstable equilibrium): these crossings are
// bracketed on a grid and refined with Brent, and G is a cumulative GSL quadrature between them. G at
// beta = pi can exceed G at the unstable equilibrium (F rises above W again before the menisci meet),
// which is why the maximum is taken over all candidates rather than at the first.
double critical_froude_fixed_angle(double W, double R, double theta_rad, ImpactStart start, double bath_width) {
  if (!(W > 0) || R < 0 || !(theta_rad > 0) || theta_rad > kPi)
    throw std::invalid_argument("critical_froude_fixed_angle: need W > 0, R >= 0, 0 < theta <= pi");
  if (R == 0 && theta_rad != kPi)
    throw std::invalid_argument("critical_froude_fixed_angle: R = 0 needs theta = pi (point load)");
  GslHandlerOff off;
  double G = 0, G_max = 0;
  // Adds the work on [b_from, b_to] to G, updating G_max at the candidate maxima.
  auto follow = [&](double b_from, double b_to, const Fn& force, const Fn& depth_rate) {
    const Fn excess = [&](double b) { return force(b) - W; };
    const Fn work_rate = [&](double b) { return excess(b) * depth_rate(b); };
    std::vector<double> candidates;
    constexpr int kGrid = 4000;
    double b_prev = b_from, e_prev = excess(b_from);
    for (int i = 1; i <= kGrid; ++i) {
      const double b = b_from + (b_to - b_from) * i / kGrid, e = excess(b);
      if (e_prev > 0 && e <= 0) candidates.push_back(brent_root(excess, b_prev, b));
      b_prev = b;
      e_prev = e;
    }
    candidates.push_back(b_to);
    for (const double b : candidates) {
      G += integrate(work_rate, b_from, b);
      G_max = std::max(G_max, G);
      b_from = b;
    }
  };
  if (!(bath_width > 0)) throw std::invalid_argument("critical_froude_fixed_angle: need bath_width > 0");
  // In a bath of width L_b the level rises by F / L_b (Keller): the body's depth below the initial
  // level grows by the local depth's rate less F'(beta) / L_b.
  const Fn force = [&](double b) { return fixed_angle_force(b, R, theta_rad); };
  const Fn depth_rate = [&](double b) {
    return centre_depth_rate(b, R, theta_rad) - force_rate(b, R, theta_rad) / bath_width;
  };
  const double beta_flat = kPi - theta_rad;
  if (start == ImpactStart::first_touch) {
    follow(first_touch_beta(R, theta_rad), kPi, force, depth_rate);
  } else {
    // Flat interface: Z_c = -R cos beta, only the hydrostatic pressure on the wetted segment acts.
    const Fn flat_force = [&](double b) { return R * R * (b - std::sin(b) * std::cos(b)); };
    const Fn flat_rate = [&](double b) { return R * std::sin(b) - 2.0 * R * R * std::sin(b) * std::sin(b) / bath_width; };
    follow(0.0, beta_flat, flat_force, flat_rate);
    follow(beta_flat, kPi, force, depth_rate);
  }
  return std::sqrt(2.0 * G_max / W);
}

// ---------------------------------------------------------------------------------------------
// Static floating

double static_W(double psi, double R, double theta_rad) { return fixed_angle_force(psi, R, theta_rad); }

// Grid search for the best point, then Brent minimisation of -W on the neighbouring cells. A maximum
// at an end of the interval (e.g. R = 0, theta < 90 deg: alpha = theta at psi = pi) is returned as is.
double static_W_max(double R, double theta_rad) {
  if (R < 0 || !(theta_rad > 0) || theta_rad > kPi)
    throw std::invalid_argument("static_W_max: need R >= 0, 0 < theta <= pi");
  GslHandlerOff off;
  const double lo = std::max(0.0, kPi - theta_rad), hi = kPi;
  constexpr int kGrid = 2000;
  auto psi_at = [&](int i) { return lo + (hi - lo) * i / kGrid; };
  int best = 0;
  for (int i = 1; i <= kGrid; ++i)
    if (static_W(psi_at(i), R, theta_rad) > static_W(psi_at(best), R, theta_rad)) best = i;
  const double W_grid = static_W(psi_at(best), R, theta_rad);
  if (best == 0 || best == kGrid) return W_grid;

  const Fn minus_W = [&](double psi) { return -static_W(psi, R, theta_rad); };
  const double a = psi_at(best - 1), b = psi_at(best + 1);
  // Brent needs f(guess) strictly below both ends; a flat top within round-off is already converged.
  // Its x resolution is ~sqrt(DBL_EPSILON) psi, hence the 1e-6 interval test (W error ~1e-12).
  if (!(minus_W(psi_at(best)) < std::min(minus_W(a), minus_W(b)))) return W_grid;
  gsl_function gf{&call_fn, const_cast<Fn*>(&minus_W)};
  gsl_min_fminimizer* s = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
  check(gsl_min_fminimizer_set(s, &gf, psi_at(best), a, b), "minimiser bracket");
  int status = GSL_CONTINUE;
  for (int it = 0; it < 200 && status == GSL_CONTINUE; ++it) {
    status = gsl_min_fminimizer_iterate(s);
    if (status != GSL_SUCCESS) break;
    status = gsl_min_test_interval(gsl_min_fminimizer_x_lower(s), gsl_min_fminimizer_x_upper(s), 1e-6, 0.0);
  }
  const double W_max = -gsl_min_fminimizer_f_minimum(s);
  gsl_min_fminimizer_free(s);
  check(status, "maximising W(psi)");
  return std::max(W_max, W_grid);
}

}  // namespace fvpm::verify
