// Linear capillary-gravity response to a line load, docs/method.md 10.8.
#include "line_load.hpp"

#include <cmath>
#include <map>
#include <mutex>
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

namespace {

// Z(t_n) = sum_j P_j [M(t_n - t_{j-1}) - M(t_n - t_j)] = sum_j P_j D_{n-j}, D_m = M((m+1) dt) - M(m dt):
// the response of a load held on one interval, on intervals of dt.
std::vector<double> interval_responses(double dt, int steps) {
  std::vector<double> D(steps);
  double M_prev = 0.0;
  for (int m = 0; m < steps; ++m) {
    const double M_next = line_load_step_response((m + 1) * dt);
    D[m] = M_next - M_prev;
    M_prev = M_next;
  }
  return D;
}

// The load P_n that puts the contact point at depth Z_n, given the loads before it.
double load_for_depth(double Z_n, const std::vector<double>& P, const std::vector<double>& D, int n) {
  double earlier = 0.0;
  for (int j = 1; j < n; ++j) earlier += P[j] * D[n - j];
  return (Z_n - earlier) / D[0];
}

}  // namespace

std::vector<double> line_load_push(double U, double dt, int steps) {
  if (!(U > 0) || !(dt > 0) || steps < 1) throw std::invalid_argument("line_load_push: need U, dt > 0, steps >= 1");
  const std::vector<double> D = interval_responses(dt, steps);
  std::vector<double> P(steps + 1, 0.0);  // P[0] unused: the load before the push is zero
  for (int n = 1; n <= steps; ++n) P[n] = load_for_depth(U * n * dt, P, D, n);
  return P;
}

namespace {

// The coupled body on a given interval-response table D of step dt (docs/method.md 10.8).
LineLoadImpact coupled_impact(double W, double F, double sink_depth, double dt, const std::vector<double>& D) {
  const int steps = int(D.size());
  std::vector<double> P(steps + 1, 0.0);
  LineLoadImpact out;
  double Z = 0.0, V = F, force = 0.0;
  for (int n = 1; n <= steps; ++n) {
    V += dt * (1.0 - force / W);  // W Z'' = W - F, semi-implicit Euler
    Z += dt * V;
    P[n] = load_for_depth(Z, P, D, n);
    force = saturated_line_force(P[n]);
    out.max_depth = std::max(out.max_depth, Z);
    out.t_decided = n * dt;
    if (Z >= sink_depth) return out.sinks = true, out;
    if (V <= 0.0) return out;
  }
  throw std::runtime_error(fmt::format("line_load_impact(W = {}, F = {}): undecided at t = {}", W, F, steps * dt));
}

void check_impact_arguments(double W, double sink_depth, double dt, double t_max) {
  if (!(W > 0) || !(sink_depth > 0) || !(dt > 0) || !(t_max > dt))
    throw std::invalid_argument("line_load_impact: need W, sink_depth, dt > 0 and t_max > dt");
}

}  // namespace

LineLoadImpact line_load_impact(double W, double F, double sink_depth, double dt, double t_max) {
  check_impact_arguments(W, sink_depth, dt, t_max);
  if (!(F > 0)) throw std::invalid_argument("line_load_impact: need F > 0");
  return coupled_impact(W, F, sink_depth, dt, interval_responses(dt, int(std::ceil(t_max / dt))));
}

namespace {

// The interval responses of step dt, computed once per step and length: a regime page asks for
// F_c at a dozen weights, each a bisection over F, and the table (thousands of quadratures) is
// the same for all of them.
const std::vector<double>& shared_interval_responses(double dt, int steps) {
  static std::mutex guard;
  static std::map<std::pair<double, int>, std::vector<double>> tables;
  const std::lock_guard<std::mutex> lock(guard);
  auto it = tables.find({dt, steps});
  if (it == tables.end()) it = tables.emplace(std::pair{dt, steps}, interval_responses(dt, steps)).first;
  return it->second;  // map nodes never move
}

}  // namespace

double line_load_critical_froude(double W, double sink_depth, double tol, double dt, double t_max) {
  check_impact_arguments(W, sink_depth, dt, t_max);
  const std::vector<double>& D = shared_interval_responses(dt, int(std::ceil(t_max / dt)));
  const auto sinks = [&](double F) { return coupled_impact(W, F, sink_depth, dt, D).sinks; };
  double lo = 0.0, hi = 1.0;
  while (!sinks(hi)) {
    lo = hi, hi *= 2.0;
    if (hi > 50.0) throw std::runtime_error(fmt::format("line_load_critical_froude(W = {}): no sinking F below 50", W));
  }
  while (hi - lo > tol * hi) {
    const double mid = 0.5 * (lo + hi);
    (sinks(mid) ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

double saturated_line_force(double P) { return 2.0 * std::sin(std::atan(0.5 * P)); }

double line_load_push_force(double U, double Z, int steps) {
  if (!(Z > 0)) throw std::invalid_argument("line_load_push_force: need Z > 0");
  return saturated_line_force(line_load_push(U, Z / U / steps, steps).back());
}

}  // namespace fvpm::verify
