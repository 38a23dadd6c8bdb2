// Elliptical drop oscillation (paper section IV.B, Figs. 10-13): a square drop is relaxed to rest
// (Oh = 0.0166), its final state is deformed by the paper's eq. (21) and released. The period of the
// n = 2 mode is compared with Rayleigh's tau = 2 pi sqrt(rho R^3 / (6 sigma)) (eq. 18) and the viscous
// damping with the linear theory of the 2-D drop (harness/oscillation_fit.hpp). Gates and the
// provenance of every number: verification/cases/rayleigh/gates.toml, verification/cases/rayleigh/README.md.
//
// Measures (docs/method.md 11): D = (Ixx - Iyy)/(Ixx + Iyy) is first order in the deformation and has
// period tau; it is fitted with a damped sinusoid. K* (paper) is second order, period tau/2, and its
// mean follows the decaying envelope; it is fitted with the baseline term for the period cross-check.
//
// tau uses the relaxed drop's R = sqrt(sum V / pi) (eq. 20) and its actual mean density
// rho = M / (pi R^2): the Laplace pressure compresses the weakly compressible fluid by 1.6% above rho0
// (Tait), which alone would shift T / tau by 0.8% if tau were computed with rho0.
//
// Damping: the fitted rate of a viscous drop is the physical rate plus the scheme's own (numerical)
// damping, which the inviscid drop at the same resolution and amplitude measures; the damping gates
// compare lambda(Oh) - lambda(0) with the linear theory (rates of independent weak dissipations add).
//
// Independent runs go to two worker threads (each run is deterministic and touches only its own
// data, so results do not depend on the scheduling); below 2048 particles the solver's own loops
// are serial, so this uses the two cores the tiers are budgeted for.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "fvpm/eos.hpp"
#include "fvpm/simulation.hpp"
#include "harness/case.hpp"
#include "harness/drop_data.hpp"
#include "harness/metrics.hpp"
#include "harness/oscillation_fit.hpp"
#include "harness/table.hpp"
#include "harness/workers.hpp"

using namespace fvpm;
using namespace fvpm::verify;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------- runs

Scene base_scene(int L_over_dx, double Oh) {
  Scene s = load_scene(FVPM_SOURCE_DIR "/verification/cases/laplace/laplace.toml");
  s.drop.L_over_dx = L_over_dx;
  s.fluid.mu = Oh * std::sqrt(s.fluid.rho0 * s.fluid.sigma * s.drop.L);  // Oh = mu / sqrt(rho sigma L)
  s.output.history_every = std::max(1, static_cast<int>(std::lround(10.0 * L_over_dx / 25.0)));
  return s;
}

// The relaxed circular drop of one resolution: its final state and the Rayleigh period of it.
struct Relaxed {
  int n = 0;
  std::filesystem::path final_csv;
  RunResult r;
  double R = 0, rho = 0, tau = 0, c_sound = 0;  // eq. (20) radius, M / (pi R^2), eq. (18), c(rho)
};

struct Spec {
  std::string tag;
  int n;
  double Oh, e, t_end_star, fit_end_star;
};

struct EllipseRun {
  Spec spec;
  const Relaxed* relaxed = nullptr;
  RunResult r;
  OscillationFit fD, fK;
  double T_over_tau = kNaN, T_err_over_tau = kNaN;
  double KE_scale = 0;  // 2 pi R sigma (paper Fig. 12)
};

std::string g_tag(const char* what, double x) {  // gate names: damping_Oh0_0166
  std::string s = fmt::format("{}{}", what, x);
  for (char& c : s) if (c == '.') c = '_';
  return s;
}

void relax(CaseContext& ctx, Relaxed& out, double t_relax) {
  Scene s = base_scene(out.n, 0.0166);
  s.run.t_end = t_relax;
  s.run.name = fmt::format("rayleigh_relax_Ldx{}", out.n);
  validate_scene(s);
  RunOptions opt;
  opt.out_dir = ctx.data_dir() / "runs" / fmt::format("relax_Ldx{}", out.n);
  opt.quiet = true;
  out.r = run_simulation(s, opt);
  out.final_csv = opt.out_dir / "final.csv";
  out.R = out.r.final.R_drop;
  out.rho = out.r.final.mass / (kPi * out.R * out.R);
  out.tau = 2.0 * kPi * std::sqrt(out.rho * std::pow(out.R, 3) / (6.0 * s.fluid.sigma));
  const TaitEOS eos{s.fluid.rho0, s.fluid.c0, s.fluid.gamma};
  out.c_sound = eos.sound_speed(out.rho);
}

void run_ellipse(CaseContext& ctx, EllipseRun& er) {
  const Spec& sp = er.spec;
  const Relaxed& rx = *er.relaxed;
  Scene s = base_scene(sp.n, sp.Oh);
  s.initial.from = rx.final_csv.string();
  s.initial.deform = "ellipse";
  s.initial.e = sp.e;
  s.initial.zero_velocity = true;
  s.run.t_end = sp.t_end_star * rx.tau;
  s.run.name = "rayleigh_" + sp.tag;
  validate_scene(s);
  RunOptions opt;
  opt.out_dir = ctx.data_dir() / "runs" / sp.tag;
  opt.quiet = true;
  er.r = run_simulation(s, opt);
  er.KE_scale = 2.0 * kPi * rx.R * s.fluid.sigma;
}

// Fits of D (whole window) and K* (from the first quarter period on: the mapped lattice at t = 0 is
// not yet a free-surface configuration of the flow, and K* is second order there).
void fit_run(EllipseRun& er) {
  const double tau = er.relaxed->tau;
  std::vector<double> t, D, tK, K;
  for (const HistoryRow& h : er.r.history) {
    if (h.t > er.spec.fit_end_star * tau * (1 + 1e-12)) break;
    t.push_back(h.t);
    D.push_back(h.d.D_moment);
    if (h.t >= 0.25 * tau) { tK.push_back(h.t); K.push_back(h.d.K_star); }
  }
  er.fD = fit_damped_sinusoid(t, D);
  OscillationFitOptions ko;
  ko.baseline_decay = true;
  er.fK = fit_damped_sinusoid(tK, K, ko);
  if (er.fD.ok) {
    er.T_over_tau = er.fD.T / tau;
    er.T_err_over_tau = er.fD.T_err / tau;
  }
}

// Linear theory for one run: viscous mode of the 2-D drop with the relaxed R and rho.
struct Theory {
  double Oh_R = 0, t_c = 0;
  double lambda_lin = 0, T_d = 0;          // exact linear (incompressible) theory
  double lambda_lamb = 0, T_d_lamb = 0;    // irrotational rate 4 nu / R^2, omega_d = sqrt(omega0^2 - lambda^2)
  double T_compressible = 0;               // inviscid weakly compressible period (acoustic correction)
};

Theory theory(const Relaxed& rx, double mu, double sigma) {
  Theory th;
  th.t_c = std::sqrt(rx.rho * std::pow(rx.R, 3) / sigma);
  th.Oh_R = mu / std::sqrt(rx.rho * sigma * rx.R);
  const std::complex<double> s = drop_mode_viscous(2, th.Oh_R);
  th.lambda_lin = -s.real() / th.t_c;
  th.T_d = 2.0 * kPi * th.t_c / s.imag();
  const double w0 = std::sqrt(6.0) / th.t_c;
  th.lambda_lamb = 4.0 * mu / (rx.rho * rx.R * rx.R);
  th.T_d_lamb = 2.0 * kPi / std::sqrt(w0 * w0 - th.lambda_lamb * th.lambda_lamb);
  th.T_compressible = 2.0 * kPi / (w0 * drop_mode_compressible_ratio(2, w0 * rx.R / rx.c_sound));
  return th;
}

// ---------------------------------------------------------------- data files

Rows history_rows(const EllipseRun& er) {
  Rows rows;
  const double tau = er.relaxed->tau;
  const double fit_end = er.spec.fit_end_star * tau * (1 + 1e-12);
  for (const HistoryRow& h : er.r.history) {
    const bool in_fit = h.t <= fit_end;
    rows.push_back({h.t / tau, h.d.D_moment, in_fit && er.fD.ok ? er.fD(h.t) : kNaN, h.d.K_star,
                    in_fit && er.fK.ok && h.t >= 0.25 * tau ? er.fK(h.t) : kNaN, h.d.KE / er.KE_scale,
                    er.r.value(h, "eps_p"), er.r.value(h, "p_spread"), h.d.Mach_max});
  }
  return rows;
}

void write_eps_r(CaseContext& ctx, const EllipseRun& er, const std::string& file) {
  const RunResult& r = er.r;
  write_table(ctx.data_dir() / file, {"r_star", "eps_p_i", "free_surface"}, pressure_error_rows(r),
              {fmt::format("{}: t* = {:.4g}, eps_p = {:.6g}, p_spread = {:.3g}", er.spec.tag,
                           r.t_final / er.relaxed->tau, r.final_value("eps_p"), r.final_value("p_spread"))});
}

// Largest conservation defects over all runs (relative to M, M U, M U L; U = sqrt(sigma/(rho L)) = 1).
struct Conservation {
  double mass = 0, momentum = 0, angular = 0;
};
void add_conservation(Conservation& c, const RunResult& r) {
  const double M0 = r.history.front().d.mass;
  for (const HistoryRow& h : r.history) {
    c.mass = std::max(c.mass, std::abs(h.d.mass - M0) / M0);
    c.momentum = std::max(c.momentum, h.d.momentum.norm() / M0);
    c.angular = std::max(c.angular, std::abs(h.d.angular_momentum) / M0);
  }
}

void print_fit(const EllipseRun& er) {
  const OscillationFit& f = er.fD;
  const double tau = er.relaxed->tau;
  std::printf("  rayleigh %-14s L/dx = %2d, Oh = %-6g e = %-5g: D fit %s: T/tau = %.5f +- %.1e, lambda = %.4f +- %.1e /s,"
              " A = %.4f, chi2_red = %.2e | K*: 2T/tau = %.5f +- %.1e (%s) | %ld steps, %.1f s\n",
              er.spec.tag.c_str(), er.spec.n, er.spec.Oh, er.spec.e, f.ok ? "ok" : f.message.c_str(), f.T / tau,
              f.T_err / tau, f.lambda, f.lambda_err, f.A, f.chi2_reduced, 2 * er.fK.T / tau, 2 * er.fK.T_err / tau,
              er.fK.ok ? "ok" : er.fK.message.c_str(), er.r.steps, er.r.wall_seconds);
}


// ---------------------------------------------------------------- the case's steps

constexpr double sigma = 1.0;  // laplace.toml: rho0 = sigma = L = 1
// Oh values: 0.0166 (paper), 0.0664 = 4 x 0.0166 (amplitude falls ~2.5x per period: clearly visible).
constexpr double OhA = 0.0166, OhB = 0.0664;
constexpr double t_relax = 3.0;  // [s] t* ~ 2.6: KE* ~ 4e-8, p_spread <= 2e-3 (velocities are zeroed anyway)
constexpr double t_decay = 13.0;  // [t*] Oh = 0.0664: p_spread ~ 4e-5 (it creeps down at ~0.3/s after t* ~ 8)

// The tier's runs: relaxations at `res`, then the released drops of `specs`.
struct Plan {
  std::vector<int> res;
  int n_main = 0;  // the resolution of the gated runs
  std::vector<Spec> specs;
};

Plan plan(bool quick) {
  const double t_cycles = quick ? 2.5 : 3.25;  // fit window [t*]: three cycles of D (paper Fig. 11) in the full tier
  Plan p;
  p.res = quick ? std::vector<int>{12} : std::vector<int>{16, 25, 35};
  p.n_main = quick ? 12 : 25;
  for (int n : p.res) p.specs.push_back({fmt::format("inv_Ldx{}", n), n, 0.0, 0.55, t_cycles, t_cycles});
  p.specs.push_back({fmt::format("viscB_Ldx{}", p.n_main), p.n_main, OhB, 0.55, quick ? t_cycles : t_decay, t_cycles});
  if (!quick) {
    p.specs.push_back({"viscA_Ldx25", 25, OhA, 0.55, t_cycles, t_cycles});
    p.specs.push_back({"inv_Ldx25_e0.525", 25, 0.0, 0.525, t_cycles, t_cycles});  // half the deformation
    p.specs.push_back({"inv_Ldx25_e0.6", 25, 0.0, 0.6, t_cycles, t_cycles});      // twice the deformation
    p.specs.push_back({"inv_Ldx16_e0.525", 16, 0.0, 0.525, t_cycles, t_cycles});
    p.specs.push_back({"viscA_Ldx16", 16, OhA, 0.55, t_cycles, t_cycles});
    p.specs.push_back({"viscB_Ldx16", 16, OhB, 0.55, t_cycles, t_cycles});
  }
  return p;
}

// Every run on two workers: the relaxations, then the released drops that start from them, the
// costliest first (cost ~ (L/dx)^3 t), so the two workers finish together. Then the fits.
void run_plan(CaseContext& ctx, const Plan& p, std::map<int, Relaxed>& relaxed, std::vector<EllipseRun>& runs) {
  std::vector<Relaxed*> relaxations;
  for (int n : p.res) {
    relaxed[n].n = n;
    relaxations.push_back(&relaxed[n]);  // map nodes are stable; no map access from the workers
  }
  std::sort(relaxations.begin(), relaxations.end(), [](const Relaxed* a, const Relaxed* b) { return a->n > b->n; });
  run_on_workers(relaxations, 2, [&ctx](Relaxed& rx) { relax(ctx, rx, t_relax); });
  runs.resize(p.specs.size());
  std::vector<EllipseRun*> released;
  for (size_t k = 0; k < p.specs.size(); ++k) {
    runs[k].spec = p.specs[k];
    runs[k].relaxed = &relaxed[p.specs[k].n];
    released.push_back(&runs[k]);
  }
  auto cost = [](const EllipseRun* r) { return std::pow(r->spec.n / 25.0, 3) * r->spec.t_end_star; };
  std::stable_sort(released.begin(), released.end(), [&](const EllipseRun* a, const EllipseRun* b) { return cost(a) > cost(b); });
  run_on_workers(released, 2, [&ctx](EllipseRun& er) { run_ellipse(ctx, er); });
  for (int n : p.res) {
    const Relaxed& rx = relaxed[n];
    std::printf("  rayleigh relax L/dx = %d: R = %.6f, rho = M/(pi R^2) = %.6f, tau = %.6f s, KE* = %.2e, "
                "p_spread = %.2e, %.1f s\n", n, rx.R, rx.rho, rx.tau, rx.r.final_value("KE_star"),
                rx.r.final_value("p_spread"), rx.r.wall_seconds);
  }
  for (EllipseRun& er : runs) {
    fit_run(er);
    print_fit(er);
  }
}

const EllipseRun& find_run(const std::vector<EllipseRun>& runs, const std::string& tag) {
  for (const EllipseRun& er : runs)
    if (er.spec.tag == tag) return er;
  throw std::logic_error("rayleigh: no run " + tag);
}

// Each run's history with its fits (hist_TAG.dat), and one row per run of fits and theory (fits.dat).
void write_histories_and_fits(CaseContext& ctx, const std::vector<EllipseRun>& runs) {
  for (const EllipseRun& er : runs) {
    const OscillationFit &f = er.fD, &g = er.fK;
    write_table(ctx.data_dir() / ("hist_" + er.spec.tag + ".dat"),
                {"t_star", "D", "D_fit", "K_star", "K_fit", "KE_star", "eps_p", "p_spread", "Mach_max"}, history_rows(er),
                {fmt::format("run {}: L/dx = {}, Oh = {}, e = {}, tau = {:.9g} s (R = {:.9g}, rho = {:.9g})", er.spec.tag,
                             er.spec.n, er.spec.Oh, er.spec.e, er.relaxed->tau, er.relaxed->R, er.relaxed->rho),
                 fmt::format("D fit on t* <= {}: ok = {} ({}), T/tau = {:.6f} +- {:.2g}, lambda = {:.5f} +- {:.2g} 1/s, "
                             "A = {:.5f}, c = {:.3g}, chi2_red = {:.3g}", er.spec.fit_end_star, f.ok, f.message,
                             f.T / er.relaxed->tau, f.T_err / er.relaxed->tau, f.lambda, f.lambda_err, f.A, f.c, f.chi2_reduced),
                 fmt::format("K* fit on 0.25 <= t* <= {} (with decaying baseline): ok = {} ({}), 2T/tau = {:.6f} +- {:.2g}, "
                             "lambda/2 = {:.5f} +- {:.2g} 1/s", er.spec.fit_end_star, g.ok, g.message,
                             2 * g.T / er.relaxed->tau, 2 * g.T_err / er.relaxed->tau, g.lambda / 2, g.lambda_err / 2)});
  }
  Rows summary;
  std::vector<std::string> summary_comments{"rows: " };
  for (size_t k = 0; k < runs.size(); ++k) {
    const EllipseRun& er = runs[k];
    const Theory th = theory(*er.relaxed, er.spec.Oh, sigma);
    const double tau = er.relaxed->tau;
    summary.push_back({double(k), double(er.spec.n), er.spec.Oh, er.spec.e, er.fD.A, er.fD.T / tau, er.fD.T_err / tau,
                       er.fD.lambda, er.fD.lambda_err, 2 * er.fK.T / tau, 2 * er.fK.T_err / tau, th.lambda_lin,
                       th.lambda_lamb, th.T_d / tau, th.T_compressible / tau, er.fD.chi2_reduced, er.r.wall_seconds});
    summary_comments[0] += fmt::format("{}={} ", k, er.spec.tag);
  }
  write_table(ctx.data_dir() / "fits.dat",
              {"run", "L_over_dx", "Oh", "e", "A_D", "T_over_tau", "T_err_over_tau", "lambda", "lambda_err",
               "TK2_over_tau", "TK2_err_over_tau", "lambda_lin", "lambda_lamb", "Td_lin_over_tau",
               "T_compressible_over_tau", "chi2_reduced", "wall_seconds"},
              summary, summary_comments);
}

// Period error against resolution (inviscid, e = 0.55) and the continuum offset it converges to;
// returns T/tau - 1 per resolution.
std::vector<double> write_period_convergence(CaseContext& ctx, const Plan& p, const std::map<int, Relaxed>& relaxed,
                                             const std::vector<EllipseRun>& runs) {
  Rows conv;
  std::vector<double> errs;
  for (int n : p.res) {
    const EllipseRun& er = find_run(runs, fmt::format("inv_Ldx{}", n));
    const Relaxed& rx = relaxed.at(n);
    const Theory th = theory(rx, 0.0, sigma);
    errs.push_back(er.T_over_tau - 1.0);
    // The cost of this period: its relaxation run plus the released drop (work-precision page).
    conv.push_back({double(n), 1.0 / n, er.T_over_tau - 1.0, er.T_err_over_tau, th.T_compressible / rx.tau - 1.0,
                    er.fD.lambda, rx.r.wall_seconds + er.r.wall_seconds});
  }
  write_table(ctx.data_dir() / "period_convergence.dat",
              {"L_over_dx", "dx_over_L", "T_over_tau_minus_1", "T_err_over_tau", "compressible_minus_1", "lambda_numerical",
               "wall_seconds"},
              conv, {"inviscid drop, e = 0.55; tau from the relaxed R and rho; compressible: acoustic correction of the "
                     "continuum period (harness/oscillation_fit.hpp)",
                     "wall_seconds: relaxation + released run (two runs share the 2 cores: timings are indicative)"});
  return errs;
}

// Amplitude effect (full tier): T/tau against A_D^2 at L/dx = 25 (and 16), line fit T/tau = a + b A^2.
void write_amplitude(CaseContext& ctx, const std::vector<EllipseRun>& runs) {
  Rows amp;
  std::vector<double> a2, tt;
  for (const char* tag : {"inv_Ldx25_e0.525", "inv_Ldx25", "inv_Ldx25_e0.6", "inv_Ldx16_e0.525", "inv_Ldx16"}) {
    const EllipseRun& er = find_run(runs, tag);
    amp.push_back({double(er.spec.n), er.spec.e, er.fD.A, er.fD.A * er.fD.A, er.T_over_tau, er.T_err_over_tau});
    if (er.spec.n == 25) {
      a2.push_back(er.fD.A * er.fD.A);
      tt.push_back(er.T_over_tau);
    }
  }
  const LineFit amp_fit = fit_line(a2, tt);
  write_table(ctx.data_dir() / "amplitude.dat", {"L_over_dx", "e", "A_D", "A_D_squared", "T_over_tau", "T_err_over_tau"},
              amp, {fmt::format("L/dx = 25: T/tau = {:.6f} + {:.5f} A_D^2 (slope +- {:.2g})", amp_fit.intercept,
                                amp_fit.slope, amp_fit.slope_stderr)});
  write_table(ctx.data_dir() / "amplitude_fit.dat", {"intercept", "slope", "slope_stderr"},
              {{amp_fit.intercept, amp_fit.slope, amp_fit.slope_stderr}});
  const double A = find_run(runs, "inv_Ldx25").fD.A;
  std::printf("  rayleigh amplitude effect at L/dx = 25: T/tau = %.5f + %.4f A_D^2 (+- %.2g); at A_D = %.3f: +%.3f%%\n",
              amp_fit.intercept, amp_fit.slope, amp_fit.slope_stderr, A, 100 * amp_fit.slope * A * A);
}

// The viscous runs against linear theory, per tag: the damping rate beyond the inviscid drop's and
// the period, each as a ratio to the theory's.
struct DampingRatios {
  std::map<std::string, double> damping, period;
};

// Damping: fitted rates, the numerical part (inviscid drop), their difference and the theory; and
// the linear-theory curve lambda t_c against Oh_R (exact and irrotational), for the damping figure.
DampingRatios write_damping(CaseContext& ctx, const Plan& p, const std::vector<EllipseRun>& runs, bool quick) {
  Rows damp;
  struct Visc {
    std::string tag, inv;
    double Oh;
  };
  // Sorted by Oh, then L/dx (the report draws lines through them in this order).
  std::vector<Visc> viscs;
  if (!quick) {
    viscs.push_back({"viscA_Ldx16", "inv_Ldx16", OhA});
    viscs.push_back({"viscA_Ldx25", "inv_Ldx25", OhA});
    viscs.push_back({"viscB_Ldx16", "inv_Ldx16", OhB});
  }
  viscs.push_back({fmt::format("viscB_Ldx{}", p.n_main), fmt::format("inv_Ldx{}", p.n_main), OhB});
  DampingRatios ratios;
  for (const Visc& v : viscs) {
    const EllipseRun &er = find_run(runs, v.tag), &inv = find_run(runs, v.inv);
    const Theory th = theory(*er.relaxed, er.spec.Oh, sigma);
    const double dl = er.fD.lambda - inv.fD.lambda, dl_err = std::hypot(er.fD.lambda_err, inv.fD.lambda_err);
    const bool ok = er.fD.ok && inv.fD.ok;
    ratios.damping[v.tag] = ok ? dl / th.lambda_lin : kNaN;
    ratios.period[v.tag] = er.fD.ok ? er.fD.T / th.T_d : kNaN;
    damp.push_back({double(er.spec.n), v.Oh, th.Oh_R, er.fD.lambda, er.fD.lambda_err, inv.fD.lambda, dl, dl_err,
                    th.lambda_lin, th.lambda_lamb, er.fD.T / th.T_d, er.fD.T_err / th.T_d, th.T_d / er.relaxed->tau,
                    th.T_d_lamb / er.relaxed->tau, th.t_c});
    std::printf("  rayleigh damping %s: lambda = %.4f, inviscid %.4f, difference %.4f +- %.1e /s; linear theory %.4f"
                " (irrotational 4 nu/R^2: %.4f); ratio %.4f; T/T_d = %.5f\n", v.tag.c_str(), er.fD.lambda,
                inv.fD.lambda, dl, dl_err, th.lambda_lin, th.lambda_lamb, dl / th.lambda_lin, er.fD.T / th.T_d);
  }
  write_table(ctx.data_dir() / "damping.dat",
              {"L_over_dx", "Oh", "Oh_R", "lambda", "lambda_err", "lambda_inviscid", "lambda_difference",
               "lambda_difference_err", "lambda_lin", "lambda_lamb", "T_over_Td", "T_err_over_Td", "Td_over_tau",
               "Td_lamb_over_tau", "t_c"}, damp, {"lambda_difference = lambda(Oh) - lambda(0) at the same L/dx and e = 0.55"});
  Rows curve;
  for (int k = 1; k <= 60; ++k) {
    const double OhR = 0.15 * k / 60.0;
    const std::complex<double> s = drop_mode_viscous(2, OhR);
    curve.push_back({OhR, -s.real(), 4.0 * OhR, s.imag() / std::sqrt(6.0)});
  }
  write_table(ctx.data_dir() / "damping_theory.dat", {"Oh_R", "lambda_tc_lin", "lambda_tc_lamb", "omega_d_over_omega0"},
              curve, {"2-D drop, n = 2, t_c = sqrt(rho R^3 / sigma); lamb: irrotational 2 n (n - 1) nu / R^2"});
  return ratios;
}

// Conservation: every run; angular momentum separately for the relaxation stages (symmetric
// lattices) and the released drops (deformed, irregular clouds). Returns the largest mass and
// momentum defects over all runs; the angular-momentum defects of the two kinds of run in
// angular_relax and angular_released.
struct ConservationSplit {
  Conservation all;
  double angular_relax = 0, angular_released = 0;
};
ConservationSplit write_conservation(CaseContext& ctx, const std::map<int, Relaxed>& relaxed, const std::vector<EllipseRun>& runs) {
  Conservation cons, cons_relax, cons_released;
  Rows cons_rows;
  for (const auto& [n, rx] : relaxed) {
    Conservation c;
    add_conservation(c, rx.r);
    add_conservation(cons_relax, rx.r);
    cons_rows.push_back({-1.0, double(n), c.mass, c.momentum, c.angular});
  }
  for (size_t k = 0; k < runs.size(); ++k) {
    Conservation c;
    add_conservation(c, runs[k].r);
    add_conservation(cons_released, runs[k].r);
    cons_rows.push_back({double(k), double(runs[k].spec.n), c.mass, c.momentum, c.angular});
  }
  cons.mass = std::max(cons_relax.mass, cons_released.mass);
  cons.momentum = std::max(cons_relax.momentum, cons_released.momentum);
  write_table(ctx.data_dir() / "conservation.dat", {"run", "L_over_dx", "mass", "momentum", "angular_momentum"}, cons_rows,
              {"max over the history of |M - M0| / M0, |P| / (M U), |L_z| / (M U L); run -1: relaxation stage, "
               "else the row of fits.dat"});
  std::printf("  rayleigh conservation: mass %.2e, momentum %.2e, angular momentum: relaxation %.2e, released drops %.2e\n",
              cons.mass, cons.momentum, cons_relax.angular, cons_released.angular);
  return {cons, cons_relax.angular, cons_released.angular};
}

}  // namespace

FVPM_CASE(rayleigh, "elliptical drop: Rayleigh period of the n = 2 mode, viscous damping, decay to rest") {
  const bool quick = ctx.quick();
  const auto wall0 = std::chrono::steady_clock::now();
  const Plan p = plan(quick);
  std::map<int, Relaxed> relaxed;
  std::vector<EllipseRun> runs;
  run_plan(ctx, p, relaxed, runs);

  write_histories_and_fits(ctx, runs);
  const std::vector<double> errs = write_period_convergence(ctx, p, relaxed, runs);
  if (!quick) write_amplitude(ctx, runs);
  const DampingRatios ratio = write_damping(ctx, p, runs, quick);
  // Final state of the decayed viscous drop (paper Fig. 13).
  const EllipseRun& decayed = find_run(runs, fmt::format("viscB_Ldx{}", p.n_main));
  write_eps_r(ctx, decayed, "final_eps_r.dat");
  const ConservationSplit cons = write_conservation(ctx, relaxed, runs);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  write_table(ctx.data_dir() / "timing.dat", {"wall_seconds", "runs"}, {{wall, double(runs.size() + p.res.size())}});
  std::printf("  rayleigh: %zu runs in %.1f s wall\n", runs.size() + p.res.size(), wall);

  // ---- gates ----
  const EllipseRun& inv_main = find_run(runs, fmt::format("inv_Ldx{}", p.n_main));
  if (!inv_main.fD.ok) std::printf("  rayleigh: D fit of %s failed: %s\n", inv_main.spec.tag.c_str(), inv_main.fD.message.c_str());
  if (quick) {
    ctx.gate("quick_T_over_tau_max", inv_main.T_over_tau);
    ctx.gate("quick_T_over_tau_min", inv_main.T_over_tau);
    ctx.gate("quick_damping_OhB", std::abs(ratio.damping.at(decayed.spec.tag) - 1.0));
  } else {
    ctx.gate("T_inviscid_Ldx25", std::abs(inv_main.T_over_tau - 1.0));
    double growth = -std::numeric_limits<double>::infinity();
    for (size_t k = 1; k < errs.size(); ++k) growth = std::max(growth, std::abs(errs[k]) - std::abs(errs[k - 1]));
    ctx.gate("T_error_growth", growth);
    ctx.gate("Kstar_period_crosscheck", inv_main.fK.ok && inv_main.fD.ok ? std::abs(2 * inv_main.fK.T / inv_main.fD.T - 1.0) : kNaN);
    ctx.gate(g_tag("damping_Oh", OhA), std::abs(ratio.damping.at("viscA_Ldx25") - 1.0));
    ctx.gate(g_tag("damping_Oh", OhB), std::abs(ratio.damping.at("viscB_Ldx25") - 1.0));
    ctx.gate(g_tag("period_Oh", OhA), std::abs(ratio.period.at("viscA_Ldx25") - 1.0));
    ctx.gate(g_tag("period_Oh", OhB), std::abs(ratio.period.at("viscB_Ldx25") - 1.0));
    ctx.gate("eps_p_decayed", std::abs(decayed.r.final_value("eps_p")));
    ctx.gate("p_spread_decayed", decayed.r.final_value("p_spread"));
  }
  ctx.gate("mass", cons.all.mass);
  ctx.gate("momentum", cons.all.momentum);
  // Angular momentum of the relaxation stages (symmetric lattices) and of the released drops,
  // deformed clouds whose pair forces are not central: the internal torque's removal keeps both
  // at round-off (docs/method.md 2.6).
  ctx.gate("angular_momentum_relaxation", cons.angular_relax);
  ctx.gate("angular_momentum_released", cons.angular_released);
}
