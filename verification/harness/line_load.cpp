// Linear capillary-gravity response to a line load, docs/method.md 10.8.
#include "line_load.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>
#include <gsl/gsl_integration.h>

#include "gsl_guard.hpp"

namespace fvpm::verify {

double line_load_wavenumber(double omega) {
  // k^3 + k - omega^2 = 0 has one real root; the hyperbolic form of Cardano's solution has no
  // cancellation at any omega.
  return 2.0 / std::sqrt(3.0) * std::sinh(std::asinh(1.5 * std::sqrt(3.0) * omega * omega) / 3.0);
}

namespace {

// In omega the step response is 1/2 - (1/pi) int_0^inf cos(omega s) g(omega) d omega, with
// g = (dk/d omega) / (1 + k^2) = 2 omega / ((1 + 3 k^2)(1 + k^2)) ~ omega^(-5/3): a Fourier integral.
double frequency_weight(double omega, void*) {
  const double k = line_load_wavenumber(omega);
  return 2.0 * omega / ((1.0 + 3.0 * k * k) * (1.0 + k * k));
}

// Where the weight has its structure (it peaks near omega ~ 1 and is a power law beyond): the
// integral is taken over [0, split] by QAWO and beyond by QAWF. QAWF from 0 alone, whose first
// cycle is pi / s long, returns 0 with a success status for some s < 1e-3.
constexpr double split = 50.0;

struct Workspaces {
  static constexpr std::size_t limit = 2000;
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(limit), *cycles = gsl_integration_workspace_alloc(limit);
  gsl_integration_qawo_table *near, *far;
  explicit Workspaces(double s)
      : near(gsl_integration_qawo_table_alloc(s, split, GSL_INTEG_COSINE, 50)),
        far(gsl_integration_qawo_table_alloc(s, 1.0, GSL_INTEG_COSINE, 50)) {}
  ~Workspaces() {
    gsl_integration_qawo_table_free(far);
    gsl_integration_qawo_table_free(near);
    gsl_integration_workspace_free(cycles);
    gsl_integration_workspace_free(w);
  }
  Workspaces(const Workspaces&) = delete;
  Workspaces& operator=(const Workspaces&) = delete;
};

}  // namespace

double line_load_step_response(double s) {
  if (!(s >= 0)) throw std::invalid_argument("line_load_step_response: need s >= 0");
  if (s == 0) return 0.0;
  const GslHandlerOff guard;
  Workspaces q(s);
  gsl_function f{frequency_weight, nullptr};
  double near = 0, far = 0, err_near = 0, err_far = 0;
  int status = gsl_integration_qawo(&f, 0.0, 1e-12, 1e-10, Workspaces::limit, q.w, q.near, &near, &err_near);
  if (!status) status = gsl_integration_qawf(&f, split, 1e-12, Workspaces::limit, q.w, q.cycles, q.far, &far, &err_far);
  if (status || err_near + err_far > 1e-8)
    throw std::runtime_error(fmt::format("line_load_step_response({}): {} (error estimate {:.2g})", s,
                                         status ? gsl_strerror(status) : "not converged", err_near + err_far));
  return 0.5 - (near + far) / std::numbers::pi;
}

std::vector<double> line_load_push(double U, double dt, int steps) {
  if (!(U > 0) || !(dt > 0) || steps < 1) throw std::invalid_argument("line_load_push: need U, dt > 0, steps >= 1");
  // Z(t_n) = sum_j P_j [M(t_n - t_{j-1}) - M(t_n - t_j)] = sum_j P_j D_{n-j}, D_m = M((m+1) dt) - M(m dt).
  std::vector<double> D(steps);
  double M_prev = 0.0;
  for (int m = 0; m < steps; ++m) {
    const double M_next = line_load_step_response((m + 1) * dt);
    D[m] = M_next - M_prev;
    M_prev = M_next;
  }
  std::vector<double> P(steps + 1, 0.0);  // P[0] unused: the load before the push is zero
  for (int n = 1; n <= steps; ++n) {
    double earlier = 0.0;
    for (int j = 1; j < n; ++j) earlier += P[j] * D[n - j];
    P[n] = (U * n * dt - earlier) / D[0];
  }
  return P;
}

double saturated_line_force(double P) { return 2.0 * std::sin(std::atan(0.5 * P)); }

double line_load_push_force(double U, double Z, int steps) {
  if (!(Z > 0)) throw std::invalid_argument("line_load_push_force: need Z > 0");
  return saturated_line_force(line_load_push(U, Z / U / steps, steps).back());
}

}  // namespace fvpm::verify
