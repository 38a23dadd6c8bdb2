#include "harness/oscillation_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>
#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_sf_bessel.h>
#include <gsl/gsl_vector.h>

#include "harness/gsl_guard.hpp"

namespace fvpm::verify {

namespace {

constexpr double kPi = std::numbers::pi;


// Data in scaled time s = (t - t0) / ts, so all parameters are O(1) for the solver.
struct FitData {
  const std::vector<double>* s;
  const std::vector<double>* y;
  bool baseline = false;  // sixth parameter B: + B exp(-lambda s)
};

// x = (c, A, lambda, omega, phi[, B]) in scaled time.
int model_f(const gsl_vector* x, void* params, gsl_vector* f) {
  const FitData* d = static_cast<const FitData*>(params);
  const double c = gsl_vector_get(x, 0), A = gsl_vector_get(x, 1), lam = gsl_vector_get(x, 2),
               om = gsl_vector_get(x, 3), ph = gsl_vector_get(x, 4), B = d->baseline ? gsl_vector_get(x, 5) : 0.0;
  for (size_t i = 0; i < d->s->size(); ++i) {
    const double s = (*d->s)[i];
    gsl_vector_set(f, i, c + std::exp(-lam * s) * (A * std::cos(om * s + ph) + B) - (*d->y)[i]);
  }
  return GSL_SUCCESS;
}

int model_df(const gsl_vector* x, void* params, gsl_matrix* J) {
  const FitData* d = static_cast<const FitData*>(params);
  const double A = gsl_vector_get(x, 1), lam = gsl_vector_get(x, 2), om = gsl_vector_get(x, 3),
               ph = gsl_vector_get(x, 4), B = d->baseline ? gsl_vector_get(x, 5) : 0.0;
  for (size_t i = 0; i < d->s->size(); ++i) {
    const double s = (*d->s)[i], e = std::exp(-lam * s), co = std::cos(om * s + ph), si = std::sin(om * s + ph);
    gsl_matrix_set(J, i, 0, 1.0);
    gsl_matrix_set(J, i, 1, e * co);
    gsl_matrix_set(J, i, 2, -s * e * (A * co + B));
    gsl_matrix_set(J, i, 3, -s * A * e * si);
    gsl_matrix_set(J, i, 4, -A * e * si);
    if (d->baseline) gsl_matrix_set(J, i, 5, e);
  }
  return GSL_SUCCESS;
}

// For fixed (lambda, omega) the model is linear in (c, a, b[, B]):
// y = c + e^{-lambda s}(a cos omega s + b sin omega s [+ B]). Returns the SSR and sets c, A, phi, B
// (A cos(omega s + phi) = a cos omega s + b sin omega s with a = A cos phi, b = -A sin phi).
double linear_fit(const std::vector<double>& s, const std::vector<double>& y, double lam, double om, bool baseline,
                  double& c, double& A, double& phi, double& B) {
  const size_t n = s.size(), p = baseline ? 4 : 3;
  gsl_matrix* X = gsl_matrix_alloc(n, p);
  gsl_vector* yv = gsl_vector_alloc(n);
  gsl_vector* coef = gsl_vector_alloc(p);
  gsl_matrix* cov = gsl_matrix_alloc(p, p);
  gsl_multifit_linear_workspace* w = gsl_multifit_linear_alloc(n, p);
  for (size_t i = 0; i < n; ++i) {
    const double e = std::exp(-lam * s[i]);
    gsl_matrix_set(X, i, 0, 1.0);
    gsl_matrix_set(X, i, 1, e * std::cos(om * s[i]));
    gsl_matrix_set(X, i, 2, e * std::sin(om * s[i]));
    if (baseline) gsl_matrix_set(X, i, 3, e);
    gsl_vector_set(yv, i, y[i]);
  }
  double ssr = std::numeric_limits<double>::infinity();
  if (gsl_multifit_linear(X, yv, coef, cov, &ssr, w) != GSL_SUCCESS) ssr = std::numeric_limits<double>::infinity();
  c = gsl_vector_get(coef, 0);
  const double a = gsl_vector_get(coef, 1), b = gsl_vector_get(coef, 2);
  A = std::hypot(a, b);
  phi = std::atan2(-b, a);
  B = baseline ? gsl_vector_get(coef, 3) : 0.0;
  gsl_multifit_linear_free(w);
  gsl_matrix_free(cov);
  gsl_vector_free(coef);
  gsl_vector_free(yv);
  gsl_matrix_free(X);
  return ssr;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

struct Crossings {
  std::vector<double> t;             // interpolated crossing times
  std::vector<double> ext_t, ext_a;  // extreme |y - centre| of each complete half cycle
};

Crossings find_crossings(const std::vector<double>& t, const std::vector<double>& y, double centre, double h) {
  Crossings c;
  const size_t n = t.size();
  int side = 0;  // +1 above +h, -1 below -h, 0 not yet decided
  size_t last_cross_i = 0;
  for (size_t i = 0; i < n; ++i) {
    const double d = y[i] - centre;
    const int now = d > h ? 1 : d < -h ? -1 : 0;
    if (now != 0 && side != 0 && now != side) {
      // Between the last sample on the old side of the centre and the first on the new side.
      size_t j = i;
      while (j > 0 && (y[j - 1] - centre) * now > 0) --j;
      const double y0 = y[j - 1] - centre, y1 = y[j] - centre;
      c.t.push_back(t[j - 1] + (t[j] - t[j - 1]) * y0 / (y0 - y1));
      // Extreme of the half cycle that just ended (the first one is incomplete: skipped).
      size_t k_ext = last_cross_i;
      for (size_t k = last_cross_i; k < j; ++k)
        if (std::abs(y[k] - centre) > std::abs(y[k_ext] - centre)) k_ext = k;
      if (c.t.size() >= 2) { c.ext_t.push_back(t[k_ext]); c.ext_a.push_back(std::abs(y[k_ext] - centre)); }
      last_cross_i = j;
    }
    if (now != 0) side = now;
  }
  return c;
}

// The starting point from the signal itself: the period from the crossings of a centre line, the
// decay rate from the extremes of the half cycles. Crossings use hysteresis h (the signal must pass
// beyond +-h on the far side) so that noise does not add crossings; h from the noise level of the
// second differences. Returns false (with r.message) for a signal that does not oscillate.
struct Guess {
  double mean = 0, amax = 0, T = 0, lambda = 0;
};
bool initial_guess(const std::vector<double>& t, const std::vector<double>& y, const OscillationFitOptions& opt,
                   OscillationFit& r, Guess& g) {
  const size_t n = t.size();
  for (double v : y) g.mean += v;
  g.mean /= double(n);
  for (double v : y) g.amax = std::max(g.amax, std::abs(v - g.mean));
  if (!(g.amax > 0)) {
    r.message = "constant signal";
    return false;
  }
  std::vector<double> d2;
  for (size_t i = 1; i + 1 < n; ++i) d2.push_back(std::abs(y[i + 1] - 2 * y[i] + y[i - 1]));
  const double noise = median(d2) / (0.6745 * std::sqrt(6.0));  // sigma of white noise from its 2nd differences
  const double h = std::max(opt.hysteresis_noise * noise, opt.hysteresis * g.amax);
  // A damped signal's mean is biased towards its first extremes: also try the median of the second half.
  std::vector<double> tail(y.begin() + n / 2, y.end());
  Crossings cr = find_crossings(t, y, g.mean, h);
  const Crossings cr_tail = find_crossings(t, y, median(tail), h);
  if (cr_tail.t.size() > cr.t.size()) cr = cr_tail;
  r.n_crossings = static_cast<int>(cr.t.size());
  if (cr.t.size() < 3) {
    r.message = fmt::format("not oscillating: {} crossing(s) of the mean (at least 3 needed for one cycle)", cr.t.size());
    return false;
  }
  std::vector<double> half;
  for (size_t k = 1; k < cr.t.size(); ++k) half.push_back(cr.t[k] - cr.t[k - 1]);
  g.T = 2.0 * median(half);
  if (cr.ext_a.size() >= 2) {
    std::vector<double> la;
    for (double a : cr.ext_a) la.push_back(std::log(a));
    double c0, c1, v00, v01, v11, ss;
    gsl_fit_linear(cr.ext_t.data(), 1, la.data(), 1, cr.ext_t.size(), &c0, &c1, &v00, &v01, &v11, &ss);
    g.lambda = -c1;
  }
  r.T_guess = g.T;
  r.lambda_guess = g.lambda;
  return true;
}

// The parameters in scaled time s (omega ~ 1), x = {c, A, lambda, omega, phi, B}, their standard
// errors, and how the solver stopped.
struct ScaledFit {
  double x[6] = {0}, err[6] = {0};
  double ssr = 0, s2 = 0;  // sum of squared residuals; per degree of freedom
  int status = 0, info = 0, iterations = 0;
};

// Nonlinear least squares (GSL trust region) from the best omega on a grid, for which the model is
// linear in c, A cos phi, A sin phi (and B).
ScaledFit fit_scaled(const std::vector<double>& s, const std::vector<double>& y, const Guess& g, double lam_s,
                     const OscillationFitOptions& opt) {
  const size_t n = s.size();
  const bool bl = opt.baseline_decay;
  double best = std::numeric_limits<double>::infinity(), om_best = 1, c_b = g.mean, A_b = g.amax, ph_b = 0, B_b = 0;
  for (int k = 0; k <= 60; ++k) {
    const double om = 0.75 + 0.5 * k / 60.0;
    double c, A, ph, B;
    const double ssr = linear_fit(s, y, lam_s, om, bl, c, A, ph, B);
    if (ssr < best) { best = ssr; om_best = om; c_b = c; A_b = A; ph_b = ph; B_b = B; }
  }
  GslHandlerOff handler_off;
  const size_t p = bl ? 6 : 5;
  FitData data{&s, &y, bl};
  gsl_multifit_nlinear_fdf fdf;
  fdf.f = model_f;
  fdf.df = model_df;
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = p;
  fdf.params = &data;
  gsl_multifit_nlinear_parameters par = gsl_multifit_nlinear_default_parameters();
  gsl_multifit_nlinear_workspace* w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &par, n, p);
  double x0[6] = {c_b, A_b, lam_s, om_best, ph_b, B_b};
  gsl_vector_view xv = gsl_vector_view_array(x0, p);
  gsl_multifit_nlinear_init(&xv.vector, &fdf, w);
  ScaledFit out;
  out.status = gsl_multifit_nlinear_driver(opt.max_iterations, 1e-12, 1e-12, 1e-12, nullptr, nullptr, &out.info, w);
  out.iterations = static_cast<int>(gsl_multifit_nlinear_niter(w));
  const gsl_vector* x = gsl_multifit_nlinear_position(w);
  const gsl_vector* f = gsl_multifit_nlinear_residual(w);
  gsl_blas_ddot(f, f, &out.ssr);
  gsl_matrix* cov = gsl_matrix_alloc(p, p);
  gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w), 0.0, cov);
  const double dof = double(n) - double(p);
  out.s2 = out.ssr / dof;
  for (size_t k = 0; k < p; ++k) {
    out.x[k] = gsl_vector_get(x, k);
    out.err[k] = std::sqrt(std::max(0.0, gsl_matrix_get(cov, k, k)) * out.s2);
  }
  gsl_matrix_free(cov);
  gsl_multifit_nlinear_free(w);
  return out;
}

// Back to physical time (scale ts); A > 0, phi in (-pi, pi].
void to_physical(ScaledFit sf, double ts, OscillationFit& r) {
  double* xs = sf.x;
  const double* es = sf.err;
  if (xs[1] < 0) { xs[1] = -xs[1]; xs[4] += kPi; }
  if (xs[3] < 0) { xs[3] = -xs[3]; xs[4] = -xs[4]; }  // cos is even: (omega, phi) -> (-omega, -phi)
  xs[4] = std::remainder(xs[4], 2.0 * kPi);
  r.c = xs[0];
  r.A = xs[1];
  r.lambda = xs[2] / ts;
  r.omega = xs[3] / ts;
  r.phi = xs[4];
  r.c_err = es[0];
  r.A_err = es[1];
  r.lambda_err = es[2] / ts;
  r.omega_err = es[3] / ts;
  r.phi_err = es[4];
  r.B = xs[5];
  r.B_err = es[5];
  r.T = 2.0 * kPi / r.omega;
  r.T_err = 2.0 * kPi * r.omega_err / (r.omega * r.omega);
}

// Whether the fit is usable: converged, finite, at least one cycle, a significant amplitude and R^2.
void judge(const ScaledFit& sf, double span, const OscillationFitOptions& opt, OscillationFit& r) {
  if (sf.status != GSL_SUCCESS)
    r.message = fmt::format("no convergence: {} after {} iterations", gsl_strerror(sf.status), r.iterations);
  else if (!std::isfinite(r.T) || !std::isfinite(r.T_err) || !std::isfinite(r.lambda_err))
    r.message = "fit returned non-finite values";
  else if (r.T > span)
    r.message = fmt::format("fitted period {:.4g} exceeds the data span {:.4g}: less than one cycle", r.T, span);
  else if (!(r.A > 3.0 * r.A_err))
    r.message = fmt::format("amplitude {:.3g} not significant (standard error {:.3g})", r.A, r.A_err);
  else if (r.r_squared < opt.min_r_squared)
    r.message = fmt::format("poor fit: R^2 = {:.3f} < {:.3f}", r.r_squared, opt.min_r_squared);
  else {
    r.ok = true;
    r.message = fmt::format("converged ({} iterations, {})", r.iterations,
                            sf.info == 1 ? "small step" : sf.info == 2 ? "small gradient" : "small change");
  }
}

}  // namespace

double OscillationFit::operator()(double t) const {
  return c + std::exp(-lambda * (t - t0)) * (A * std::cos(omega * (t - t0) + phi) + B);
}

OscillationFit fit_damped_sinusoid(const std::vector<double>& t, const std::vector<double>& y,
                                   const OscillationFitOptions& opt) {
  OscillationFit r;
  const size_t n = t.size();
  r.n_points = static_cast<int>(n);
  if (y.size() != n) throw std::invalid_argument("fit_damped_sinusoid: t and y differ in length");
  if (n < 12) { r.message = fmt::format("too few samples ({} < 12)", n); return r; }
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(t[i]) || !std::isfinite(y[i]) || (i > 0 && !(t[i] > t[i - 1]))) {
      r.message = fmt::format("sample {} is not finite or times do not increase", i);
      return r;
    }
  r.t0 = t.front();
  Guess g;
  if (!initial_guess(t, y, opt, r, g)) return r;
  const double ts = g.T / (2.0 * kPi);  // scaled omega ~ 1
  std::vector<double> s(n);
  for (size_t i = 0; i < n; ++i) s[i] = (t[i] - r.t0) / ts;
  const ScaledFit sf = fit_scaled(s, y, g, g.lambda * ts, opt);
  r.iterations = sf.iterations;
  to_physical(sf, ts, r);
  double sst = 0;
  for (double v : y) sst += (v - g.mean) * (v - g.mean);
  r.rms_residual = std::sqrt(sf.ssr / double(n));
  r.r_squared = 1.0 - sf.ssr / sst;
  r.chi2_reduced = opt.sigma_y > 0 ? sf.s2 / (opt.sigma_y * opt.sigma_y) : sf.s2;
  judge(sf, t.back() - t.front(), opt, r);
  return r;
}

// ---------------------------------------------------------------- linear theory

namespace {

// Ratio I_{n+1}(z) / I_n(z) for complex z by the backward continued fraction
// r_k = 1 / (2 (k + 1) / z + r_{k+1}), stable for all z (Miller's algorithm).
std::complex<double> bessel_i_ratio(int n, std::complex<double> z) {
  const int N = n + 60 + static_cast<int>(4.0 * std::abs(z));
  std::complex<double> r = 0.0;
  for (int k = N; k >= n; --k) r = 1.0 / (2.0 * (k + 1) / z + r);
  return r;
}

// Dispersion function times S (no pole at S = 0): S = s R^2 / nu, W2 = n (n^2 - 1) / Oh_R^2.
std::complex<double> dispersion(int n, double W2, std::complex<double> S) {
  const std::complex<double> z = std::sqrt(S);
  const std::complex<double> G = double(n) + z * bessel_i_ratio(n, z);  // z I_n'(z) / I_n(z)
  const double nn = n, a = 2.0 * nn * (nn - 1.0);
  const std::complex<double> beta = -a / (S + 2.0 * nn * nn - 2.0 * G);  // b / a from the shear-free condition
  return S * S + a * S + W2 + beta * (2.0 * nn * (G - 1.0) * S + W2);
}

}  // namespace

std::complex<double> drop_mode_viscous(int n, double Oh_R) {
  if (n < 2) throw std::invalid_argument("drop_mode_viscous: n >= 2");
  const double w0 = std::sqrt(double(n) * (n * n - 1.0));
  if (Oh_R == 0.0) return {0.0, w0};
  if (!(Oh_R > 0)) throw std::invalid_argument("drop_mode_viscous: Oh_R >= 0");
  const double W2 = double(n) * (n * n - 1.0) / (Oh_R * Oh_R);
  const double a = 2.0 * n * (n - 1.0);
  // Start from the irrotational estimate (in units of nu / R^2): S = -a + i sqrt(W^2 - a^2).
  std::complex<double> S0(-a, std::sqrt(std::max(W2 - a * a, 0.25 * W2)));
  // Secant iteration in the complex plane.
  std::complex<double> S1 = S0 * std::complex<double>(1.0 + 1e-4, 1e-4);
  std::complex<double> F0 = dispersion(n, W2, S0), F1 = dispersion(n, W2, S1);
  for (int it = 0; it < 200; ++it) {
    if (F1 == F0) break;
    const std::complex<double> S2 = S1 - F1 * (S1 - S0) / (F1 - F0);
    S0 = S1; F0 = F1;
    S1 = S2; F1 = dispersion(n, W2, S1);
    if (std::abs(S1 - S0) <= 1e-14 * std::abs(S1)) break;
  }
  const double scale = std::abs(S1 * S1) + W2;
  if (!(std::abs(F1) <= 1e-9 * scale) || !std::isfinite(S1.real()))
    throw std::runtime_error(fmt::format("drop_mode_viscous: no root (n = {}, Oh_R = {})", n, Oh_R));
  if (!(S1.imag() > 0))
    throw std::runtime_error(fmt::format("drop_mode_viscous: mode overdamped (n = {}, Oh_R = {})", n, Oh_R));
  return S1 * Oh_R;  // s t_c = S nu / R^2 * sqrt(rho R^3 / sigma) = S Oh_R
}

double drop_mode_compressible_ratio(int n, double M) {
  if (n < 2 || !(M >= 0)) throw std::invalid_argument("drop_mode_compressible_ratio: n >= 2, M >= 0");
  // Fixed point on q = omega / omega_0: q^2 = x J_n'(x) / (n J_n(x)), x = q M.
  double q = 1.0;
  for (int it = 0; it < 200; ++it) {
    const double x = q * M;
    if (x == 0) return 1.0;
    const double Jn = gsl_sf_bessel_Jn(n, x), Jn1 = gsl_sf_bessel_Jn(n + 1, x);
    const double ratio = (n * Jn - x * Jn1) / (n * Jn);  // x J_n' = n J_n - x J_{n+1}
    if (!(ratio > 0)) throw std::runtime_error("drop_mode_compressible_ratio: M beyond the first acoustic resonance");
    const double q_new = std::sqrt(ratio);
    if (std::abs(q_new - q) < 1e-15) return q_new;
    q = q_new;
  }
  return q;
}

}  // namespace fvpm::verify
