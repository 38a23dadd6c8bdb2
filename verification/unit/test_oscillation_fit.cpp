// Damped-sinusoid fit (verification/harness/oscillation_fit.hpp) on synthetic signals with noise,
// and the linear theory of the 2-D drop mode it is compared with in the rayleigh case.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "harness/oscillation_fit.hpp"

using namespace fvpm::verify;

namespace {

struct Signal {
  std::vector<double> t, y;
};

// y = c + A exp(-lambda t) cos(omega t + phi) + N(0, sigma), n samples on [0, t_end].
Signal damped(double c, double A, double lambda, double T, double phi, double t_end, int n, double sigma,
              unsigned seed) {
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  Signal s;
  const double om = 2 * std::numbers::pi / T;
  for (int i = 0; i < n; ++i) {
    const double t = t_end * i / (n - 1);
    s.t.push_back(t);
    s.y.push_back(c + A * std::exp(-lambda * t) * std::cos(om * t + phi) + (sigma > 0 ? noise(gen) : 0.0));
  }
  return s;
}

}  // namespace

TEST_CASE("damped sinusoid: exact signal recovered to round-off level", "[fit]") {
  const Signal s = damped(0.01, 0.13, 0.3, 1.15, 0.2, 3.5, 400, 0.0, 1);
  const OscillationFit f = fit_damped_sinusoid(s.t, s.y);
  INFO(f.message);
  REQUIRE(f.ok);
  CHECK(f.T == Approx(1.15).epsilon(1e-9));
  CHECK(f.lambda == Approx(0.3).epsilon(1e-8));
  CHECK(f.A == Approx(0.13).epsilon(1e-9));
  CHECK(f.c == Approx(0.01).epsilon(1e-8));
  CHECK(f.phi == Approx(0.2).epsilon(1e-8));
  CHECK(f(1.7) == Approx(0.01 + 0.13 * std::exp(-0.3 * 1.7) * std::cos(2 * std::numbers::pi / 1.15 * 1.7 + 0.2)));
}

TEST_CASE("damped sinusoid: noisy signals, T and lambda within their stated errors", "[fit]") {
  // Several amplitudes, phases, dampings and noise levels; each fit within 4 standard errors, and
  // the standard errors are honest: about 68% of 200 noisy fits fall within one error.
  const double T = 1.1, lambda = 0.25, sigma = 0.005;
  int within_T = 0, within_l = 0, n_fits = 200;
  double chi2_sum = 0;
  for (int k = 0; k < n_fits; ++k) {
    const double phi = -3.0 + 6.0 * k / n_fits;
    const Signal s = damped(-0.02, 0.1, lambda, T, phi, 4.0, 300, sigma, 100 + k);
    OscillationFitOptions opt;
    opt.sigma_y = sigma;
    const OscillationFit f = fit_damped_sinusoid(s.t, s.y, opt);
    INFO("seed " << 100 + k << ": " << f.message);
    REQUIRE(f.ok);
    REQUIRE(std::abs(f.T - T) <= 4 * f.T_err);
    REQUIRE(std::abs(f.lambda - lambda) <= 4 * f.lambda_err);
    REQUIRE(f.T_err > 0);
    REQUIRE(f.T_err < 0.01 * T);
    within_T += std::abs(f.T - T) <= f.T_err;
    within_l += std::abs(f.lambda - lambda) <= f.lambda_err;
    chi2_sum += f.chi2_reduced;
  }
  CHECK(within_T >= 0.58 * n_fits);
  CHECK(within_T <= 0.78 * n_fits);
  CHECK(within_l >= 0.58 * n_fits);
  CHECK(within_l <= 0.78 * n_fits);
  CHECK(chi2_sum / n_fits == Approx(1.0).epsilon(0.05));
}

TEST_CASE("damped sinusoid: strong damping, few cycles, noise", "[fit]") {
  // Amplitude falls by 10 per period (Oh ~ 0.17 drop), 3 periods, noise 1% of the initial amplitude.
  const double T = 1.2, lambda = std::log(10.0) / T;
  for (unsigned seed : {7u, 8u, 9u}) {
    const Signal s = damped(0.0, 0.15, lambda, T, 0.0, 3 * T, 250, 0.0015, seed);
    const OscillationFit f = fit_damped_sinusoid(s.t, s.y);
    INFO(f.message);
    REQUIRE(f.ok);
    CHECK(std::abs(f.T - T) <= 4 * f.T_err);
    CHECK(std::abs(f.lambda - lambda) <= 4 * f.lambda_err);
    CHECK(f.T_err < 0.03 * T);
  }
}

TEST_CASE("damped sinusoid: a growing oscillation and a non-zero start time", "[fit]") {
  Signal s = damped(1.0, 0.05, -0.1, 0.5, 1.0, 2.0, 200, 1e-4, 3);
  for (double& t : s.t) t += 10.0;
  const OscillationFit f = fit_damped_sinusoid(s.t, s.y);
  INFO(f.message);
  REQUIRE(f.ok);
  CHECK(f.t0 == 10.0);
  CHECK(std::abs(f.T - 0.5) <= 4 * f.T_err);
  CHECK(std::abs(f.lambda + 0.1) <= 4 * f.lambda_err);
}

TEST_CASE("damped sinusoid with a decaying baseline: a second-order measure", "[fit]") {
  // K = K0 + b eps(t)^2, eps = e^{-lambda t} cos(omega t): period T/2, damping 2 lambda, B = A.
  const double T = 1.14, lambda = 0.22, K0 = 0.9335, b = 0.17, sigma = 2e-5;
  std::mt19937_64 gen(21);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<double> t, y;
  for (int i = 0; i < 400; ++i) {
    const double ti = 3.5 * i / 399.0, e = 0.156 * std::exp(-lambda * ti) * std::cos(2 * std::numbers::pi * ti / T);
    t.push_back(ti);
    y.push_back(K0 + b * e * e + noise(gen));
  }
  OscillationFitOptions opt;
  opt.baseline_decay = true;
  opt.sigma_y = sigma;
  const OscillationFit f = fit_damped_sinusoid(t, y, opt);
  INFO(f.message);
  REQUIRE(f.ok);
  CHECK(std::abs(2 * f.T - T) <= 4 * 2 * f.T_err);
  CHECK(std::abs(f.lambda / 2 - lambda) <= 4 * f.lambda_err / 2);
  CHECK(std::abs(f.B - f.A) <= 4 * std::hypot(f.A_err, f.B_err));
  CHECK(f.chi2_reduced == Approx(1.0).epsilon(0.2));
  // Without the baseline the same data are misfitted: the mean is not constant.
  const OscillationFit g = fit_damped_sinusoid(t, y);
  CHECK(g.rms_residual > 5 * f.rms_residual);
}

TEST_CASE("damped sinusoid: non-oscillating signals are refused", "[fit]") {
  std::mt19937_64 gen(11);
  std::normal_distribution<double> noise(0.0, 1e-3);
  Signal decay, ramp, white, tiny;
  for (int i = 0; i < 300; ++i) {
    const double t = 0.01 * i;
    decay.t.push_back(t);
    decay.y.push_back(0.2 * std::exp(-1.5 * t) + noise(gen));
    ramp.t.push_back(t);
    ramp.y.push_back(0.1 * t);
    white.t.push_back(t);
    white.y.push_back(noise(gen));
  }
  SECTION("exponential decay") {
    const OscillationFit f = fit_damped_sinusoid(decay.t, decay.y);
    INFO(f.message);
    CHECK_FALSE(f.ok);
    CHECK(f.message.find("not oscillating") != std::string::npos);
  }
  SECTION("ramp") {
    const OscillationFit f = fit_damped_sinusoid(ramp.t, ramp.y);
    INFO(f.message);
    CHECK_FALSE(f.ok);
  }
  SECTION("white noise") {
    const OscillationFit f = fit_damped_sinusoid(white.t, white.y);
    INFO(f.message);
    CHECK_FALSE(f.ok);
  }
  SECTION("constant and too short") {
    CHECK_FALSE(fit_damped_sinusoid(std::vector<double>(50, 0.0), std::vector<double>(50, 1.0)).ok);
    std::vector<double> t{0, 1, 2}, y{0, 1, 0};
    CHECK_FALSE(fit_damped_sinusoid(t, y).ok);
  }
  SECTION("less than one cycle") {
    const Signal s = damped(0, 1, 0, 10.0, 0.3, 7.0, 200, 1e-3, 5);
    const OscillationFit f = fit_damped_sinusoid(s.t, s.y);
    INFO(f.message);
    CHECK_FALSE(f.ok);
  }
}

TEST_CASE("2-D drop linear theory: inviscid, weakly viscous and compressible limits", "[fit]") {
  // Inviscid: omega t_c = sqrt(n (n^2 - 1)).
  CHECK(drop_mode_viscous(2, 0.0).imag() == Approx(std::sqrt(6.0)));
  // Small Oh_R: decay rate 2 n (n - 1) Oh_R (the irrotational, Lamb-type rate nu / R^2 in t_c units)
  // with the boundary-layer correction of a free surface, relative -(n - 1) / sqrt(2 W),
  // W = sqrt(n (n^2 - 1)) / Oh_R (from the large-|q R| expansion of the dispersion relation).
  for (int n : {2, 3, 4}) {
    for (double Oh : {1e-6, 1e-4}) {
      const std::complex<double> s = drop_mode_viscous(n, Oh);
      const double W = std::sqrt(n * (n * n - 1.0)) / Oh;
      const double lamb = 2.0 * n * (n - 1) * Oh;
      INFO("n = " << n << ", Oh_R = " << Oh);
      CHECK(-s.real() / lamb == Approx(1.0 - (n - 1) / std::sqrt(2.0 * W)).epsilon(Oh * 50));
      CHECK(s.imag() == Approx(std::sqrt(n * (n * n - 1.0))).epsilon(1e-3));
    }
  }
  // At the rayleigh case's Oh_R ~ 0.02 the exact rate is 7% below the irrotational one.
  const std::complex<double> s2 = drop_mode_viscous(2, 0.02);
  CHECK(-s2.real() / (4 * 0.02) == Approx(0.933).epsilon(2e-3));
  CHECK(s2.imag() < std::sqrt(6.0));
  // Compressible: omega / omega_0 -> 1 - M^2 / (4 n (n + 1)) for small M.
  CHECK(drop_mode_compressible_ratio(2, 0.0) == 1.0);
  CHECK(1.0 - drop_mode_compressible_ratio(2, 0.01) == Approx(1e-4 / 24).epsilon(1e-3));
  CHECK(drop_mode_compressible_ratio(2, 0.3) < 1.0);
}
