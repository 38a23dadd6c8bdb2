// Square drop relaxing to a circle (paper section IV.A, Figs. 4-9): Laplace pressure p = sigma/R,
// its first-order convergence, and the kinetic-energy floor. Gates: verification/cases/laplace/gates.toml;
// set-up, choices and results: verification/cases/laplace/README.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "fvpm/probe_rayleigh.hpp"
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

struct DropRun {
  int L_over_dx;
  double Oh;
  Scene scene;
  RunResult r;
};

// The start of a drop: the square lattice, or an irregular cloud: the lattice jittered by
// `jitter` dx (seed), with the support radius dx * R_alt on every other lattice site
// (checkerboard) if R_alt > 0 (a two-size cloud).
struct Start {
  double jitter = 0;
  unsigned seed = 1;
  double R_alt = 0;
  std::string name() const {
    if (jitter == 0 && R_alt == 0) return "lattice";
    return R_alt > 0 ? fmt::format("two-size_seed{}", seed) : fmt::format("jitter_seed{}", seed);
  }
};

std::string tag(int L_over_dx, double Oh, const Start& start = {}) {
  const std::string t = fmt::format("Ldx{}_Oh{}", L_over_dx, Oh);
  return start.jitter == 0 && start.R_alt == 0 ? t : t + "_" + start.name();
}

// One run of the plan: its settings, then its result.
struct DropJob {
  int L_over_dx;
  double Oh;
  double t_end_star;
  std::vector<double> capture_stars;
  Start start;
  DropRun d;
  double cost() const { return std::pow(L_over_dx, 3) * t_end_star; }  // particles x steps
};

DropRun run_drop(CaseContext& ctx, const DropJob& job) {
  const int L_over_dx = job.L_over_dx;
  const double Oh = job.Oh;
  const Start& start = job.start;
  Scene s = load_scene(FVPM_SOURCE_DIR "/verification/cases/laplace/laplace.toml");
  s.drop.L_over_dx = L_over_dx;
  s.fluid.mu = Oh * std::sqrt(s.fluid.rho0 * s.fluid.sigma * s.drop.L);  // Oh = mu / sqrt(rho sigma L)
  s.run.t_end = job.t_end_star * tau_nominal(s);  // the lattice's tau for every start (same sum V_i to 1e-3)
  s.run.name = "laplace_" + tag(L_over_dx, Oh, start);
  s.run.threads = 1;  // one run per worker; the numbers do not depend on the thread count
  s.drop.jitter = start.jitter;
  s.drop.seed = start.seed;
  if (start.R_alt > 0)  // starts at p = 0 like a lattice drop: m = rho0 V_i
    s.initial.from = write_two_size_cloud(ctx.data_dir() / fmt::format("cloud_{}.csv", start.name()), s,
                                          s.kernel.R_over_dx, start.R_alt);
  validate_scene(s);
  RunOptions opt;
  opt.out_dir = ctx.data_dir() / "runs" / tag(L_over_dx, Oh, start);
  opt.quiet = true;
  for (double c : job.capture_stars) opt.capture_times.push_back(c * tau_nominal(s));
  DropRun d{L_over_dx, Oh, s, run_simulation(s, opt)};
  std::printf("  laplace: L/dx = %d, Oh = %g, %s: eps_p = %.4e, KE* = %.3e, %ld steps, %.1f s\n", L_over_dx, Oh,
              start.name().c_str(), d.r.final_value("eps_p"), d.r.final_value("KE_star"), d.r.steps, d.r.wall_seconds);
  std::fflush(stdout);
  return d;
}

// Every run of the case on the tiers' two cores, one thread each, the costliest first so that the
// two workers finish together; the runs are independent and deterministic.
void run_jobs(CaseContext& ctx, std::vector<DropJob>& jobs) {
  std::vector<DropJob*> order;
  for (DropJob& j : jobs) order.push_back(&j);
  std::stable_sort(order.begin(), order.end(), [](const DropJob* a, const DropJob* b) { return a->cost() > b->cost(); });
  run_on_workers(order, tier_workers, [&ctx](DropJob& j) { j.d = run_drop(ctx, j); });
}

// Name of a gate for one Ohnesorge number: eps_p_Oh0_0166 for Oh = 0.0166.
std::string oh_gate(const char* what, double Oh) {
  std::string s = fmt::format("{}_Oh{}", what, Oh);
  for (char& c : s) if (c == '.') c = '_';
  return s;
}

Rows particle_rows(const std::vector<double>& x, const std::vector<double>& y,
                   const std::vector<std::uint8_t>& fs, double L) {
  Rows rows;
  for (size_t i = 0; i < x.size(); ++i) rows.push_back({x[i] / L, y[i] / L, double(fs[i])});
  return rows;
}

Rows history_rows(const RunResult& r) {
  Rows rows;
  const double tau = rayleigh_period(r);
  for (const HistoryRow& h : r.history)
    rows.push_back({h.t / tau, r.value(h, "KE_star"), r.value(h, "eps_p"), h.d.Mach_max});
  return rows;
}

// Largest conservation defects of a run: mass (relative), momentum and angular momentum (relative to
// M U and M U L with the capillary speed U = sqrt(sigma / (rho L))).
struct Conservation {
  double mass = 0, momentum = 0, angular = 0;
};
void add_conservation(Conservation& c, const RunResult& r) {
  const double M0 = r.history.front().d.mass, U = 1.0, L = 1.0;  // rho = sigma = L = 1 in laplace.toml
  for (const HistoryRow& h : r.history) {
    c.mass = std::max(c.mass, std::abs(h.d.mass - M0) / M0);
    c.momentum = std::max(c.momentum, h.d.momentum.norm() / (M0 * U));
    c.angular = std::max(c.angular, std::abs(h.d.angular_momentum) / (M0 * U * L));
  }
}

// Irregular starts against the lattice start at the same resolution and Oh: the history of
// KE* and |L_z| / (M U L) of each (the report's side-by-side page), and one row per start with
// the largest |L_z|, KE* and eps_p at the end.
struct IrregularRun {
  Start start;
  DropRun d;
};
void write_irregular_data(CaseContext& ctx, const DropRun& lattice, const std::vector<IrregularRun>& runs) {
  std::vector<Rows> blocks;
  std::vector<std::string> names;
  Rows table;
  auto add = [&](const Start& start, const DropRun& d) {
    Conservation c;
    add_conservation(c, d.r);
    Rows rows;
    const double M0 = d.r.history.front().d.mass, tau = rayleigh_period(d.r);  // U = L = 1 (laplace.toml)
    for (const HistoryRow& h : d.r.history)
      rows.push_back({h.t / tau, d.r.value(h, "KE_star"), std::abs(h.d.angular_momentum) / M0});
    blocks.push_back(rows);
    names.push_back("start=" + start.name());
    const double eps_p = d.r.final_value("eps_p");
    table.push_back({double(start.seed), start.jitter, start.R_alt, c.angular, d.r.final_value("KE_star"), eps_p,
                     eps_p - lattice.r.final_value("eps_p"), double(d.r.steps)});
  };
  add(Start{}, lattice);
  for (const IrregularRun& ir : runs) add(ir.start, ir.d);
  // No comment lines in the blocks file: figures.gp reads its block names from the '# ' lines.
  write_blocks(ctx.data_dir() / "irregular_history.dat", {"t_star", "KE_star", "L_star"}, blocks, {}, names);
  write_table(ctx.data_dir() / "irregular.dat",
              {"seed", "jitter", "R_alt_over_dx", "max_L_star", "KE_star_end", "eps_p", "eps_p_minus_lattice", "steps"},
              table,
              {fmt::format("L/dx = {}, Oh = {}; row 1: the lattice start; max_L_star = max over every history row of "
                           "|L_z| / (M U L), U = sqrt(sigma / (rho L)) (also the L_star column of irregular_history.dat)",
                           lattice.L_over_dx, lattice.Oh)});
}

// KE* of a drop with no energy source decays at least as fast as its slowest viscous motion,
// the n = 2 shape mode (linear theory of the 2-D drop, harness/oscillation_fit.hpp): rate
// 2 lambda_2, lambda_2 = -Re s_2 / t_c. An irregular start's KE* is that excitation decaying, or a
// floor if the cloud kept stirring itself. Returns the decay rate of ln KE* fitted (least squares)
// over the history rows from t* = t_from on, over 2 lambda_2: >= 1 without a floor. Rows below
// 1e-18, near round-off, are left out; NaN with fewer than 10 rows.
double ke_decay_over_slowest_mode(const RunResult& r, double t_from, double mu, double sigma, double rho) {
  std::vector<double> t, lnKE;
  const double tau = rayleigh_period(r);
  for (const HistoryRow& h : r.history)
    if (const double ke = r.value(h, "KE_star"); h.t / tau >= t_from && ke > 1e-18) {
      t.push_back(h.t);
      lnKE.push_back(std::log(ke));
    }
  if (t.size() < 10) return NAN;
  const double R = r.final.R_drop;
  const double t_c = std::sqrt(rho * R * R * R / sigma);
  const double lambda2 = -drop_mode_viscous(2, mu / std::sqrt(rho * sigma * R)).real() / t_c;
  return -fit_line(t, lnKE).slope / (2.0 * lambda2);
}

void write_common_data(CaseContext& ctx, const std::vector<DropRun>& sweep, const LineFit& fit) {
  Rows conv, cost;
  std::vector<Rows> shapes;
  std::vector<std::string> names;
  for (const DropRun& d : sweep) {
    conv.push_back({1.0 / d.L_over_dx, std::abs(d.r.final_value("eps_p")), d.r.final_value("eps_p")});
    cost.push_back({d.r.wall_seconds, std::abs(d.r.final_value("eps_p")), d.r.final_value("KE_star"), double(d.L_over_dx),
                    double(d.r.state.size()), d.r.particle_steps_per_second});
    shapes.push_back(particle_rows(d.r.state.x, d.r.state.y, d.r.geometry.free_surface, 1.0));
    names.push_back(fmt::format("L/dx={}", d.L_over_dx));
  }
  write_table(ctx.data_dir() / "convergence.dat", {"dx_over_L", "abs_eps_p", "eps_p"}, conv,
              {fmt::format("fit: slope {:.6g} +- {:.3g}, intercept {:.6g}", fit.slope, fit.slope_stderr, fit.intercept)});
  write_table(ctx.data_dir() / "fit.dat", {"slope", "intercept", "slope_stderr"},
              {{fit.slope, fit.intercept, fit.slope_stderr}});
  write_table(ctx.data_dir() / "cost.dat",
              {"wall_seconds", "abs_eps_p", "KE_star_final", "L_over_dx", "particles", "particle_steps_per_s"}, cost);
  write_blocks(ctx.data_dir() / "shapes.dat", {"x_over_L", "y_over_L", "free_surface"}, shapes, {}, names);
}

void write_run_data(CaseContext& ctx, const DropRun& d, const std::string& name) {
  const RunResult& r = d.r;
  write_table(ctx.data_dir() / (name + "_eps_r.dat"), {"r_star", "eps_p_i", "free_surface"}, pressure_error_rows(r));
  Rows vel;
  for (int i = 0; i < r.state.size(); ++i)
    vel.push_back({r.state.x[i], r.state.y[i], r.prim.u[i], r.prim.v[i], std::hypot(r.prim.u[i], r.prim.v[i])});
  write_table(ctx.data_dir() / (name + "_velocity.dat"), {"x", "y", "u", "v", "speed"}, vel);
}

// The Ohnesorge sweep's KE histories (main and coarse resolution), final states and snapshots.
void write_oh_sweep_data(CaseContext& ctx, const std::vector<DropRun>& oh_runs, const std::vector<DropRun>& coarse_runs) {
  std::vector<Rows> ke_main, ke_coarse;
  std::vector<std::string> names;
  for (const DropRun& d : oh_runs) { ke_main.push_back(history_rows(d.r)); names.push_back(fmt::format("Oh={}", d.Oh)); }
  write_blocks(ctx.data_dir() / "ke_main.dat", {"t_star", "KE_star", "eps_p", "Mach_max"}, ke_main, {}, names);
  for (const DropRun& d : coarse_runs) ke_coarse.push_back(history_rows(d.r));
  if (!coarse_runs.empty())
    write_blocks(ctx.data_dir() / "ke_coarse.dat", {"t_star", "KE_star", "eps_p", "Mach_max"}, ke_coarse, {}, names);
  for (const DropRun& d : oh_runs) write_run_data(ctx, d, oh_gate("final", d.Oh));
  for (const DropRun& d : oh_runs)
    if (!d.r.captures.empty()) {
      std::vector<Rows> snaps;
      std::vector<std::string> snap_names;
      for (const Capture& c : d.r.captures) {
        snaps.push_back(particle_rows(c.x, c.y, c.free_surface, 1.0));
        snap_names.push_back(fmt::format("t*={:.2f}", c.t / rayleigh_period(d.r)));
      }
      write_blocks(ctx.data_dir() / "snapshots.dat", {"x_over_L", "y_over_L", "free_surface"}, snaps, {}, snap_names);
    }
}

}  // namespace

FVPM_CASE(laplace, "square drop relaxing to a circle: Laplace pressure, convergence order, KE floor") {
  const bool quick = ctx.quick();
  // Resolution sweep at Oh = 0.0166 (paper Fig. 7) and the Ohnesorge sweep (paper Fig. 8).
  const std::vector<int> sweep_res = quick ? std::vector<int>{8, 12, 16} : std::vector<int>{10, 15, 20, 25, 35, 50};
  const std::vector<double> ohs = quick ? std::vector<double>{0.0166} : std::vector<double>{0.0, 0.00166, 0.0166, 0.166};
  const int res_main = quick ? 10 : 25;
  // End times (in the nominal tau of L / sqrt(pi)) for the KE floor, from measured decays: KE*
  // falls as ~exp(-3.6 t*) at Oh = 0.0166 and for the inviscid drop, but the strongly viscous drop
  // creeps to rest: ~exp(-0.59 t*) at Oh = 0.166, L/dx = 25 (KE* 1.1e-12 at t* = 18.7).
  auto t_floor = [&](double Oh) { return quick ? 8.0 : (Oh >= 0.1 ? 32.0 : 10.0); };
  const double t_sweep = quick ? 3.0 : 5.0;

  // The plan: indices into `jobs` by role.
  std::vector<DropJob> jobs;
  auto add = [&](int n, double Oh, double t_end_star, std::vector<double> captures = {}, Start start = {}) {
    jobs.push_back({n, Oh, t_end_star, std::move(captures), start, {}});
    return jobs.size() - 1;
  };
  std::vector<size_t> oh_jobs, coarse_jobs, sweep_jobs, irregular_jobs;
  for (double Oh : ohs)
    oh_jobs.push_back(add(res_main, Oh, t_floor(Oh),
                          Oh == 0.0166 ? std::vector<double>{0.0, 0.1, 0.25, 0.5, 1.0, 2.0} : std::vector<double>{}));
  if (!quick)
    for (double Oh : ohs) coarse_jobs.push_back(add(10, Oh, t_floor(Oh)));
  for (int n : sweep_res) {
    // The Oh sweeps already run Oh = 0.0166 at L/dx = 25 and 10 (longer): reuse them.
    if (!quick && n == res_main) { sweep_jobs.push_back(oh_jobs[2]); continue; }
    if (!quick && n == 10) { sweep_jobs.push_back(coarse_jobs[2]); continue; }
    sweep_jobs.push_back(add(n, 0.0166, t_sweep));
  }
  // Irregular starts at the main resolution, Oh = 0.0166, to the KE-floor end time: the jittered
  // lattice (three seeds; one in the quick tier) and a jittered two-size cloud (full tier).
  for (unsigned seed : quick ? std::vector<unsigned>{1} : std::vector<unsigned>{1, 2, 3})
    irregular_jobs.push_back(add(res_main, 0.0166, t_floor(0.0166), {}, Start{0.2, seed, 0.0}));
  if (!quick) irregular_jobs.push_back(add(res_main, 0.0166, t_floor(0.0166), {}, Start{0.2, 1, 1.25}));

  run_jobs(ctx, jobs);
  auto runs_of = [&](const std::vector<size_t>& idx) {
    std::vector<DropRun> out;
    for (size_t k : idx) out.push_back(jobs[k].d);
    return out;
  };
  const std::vector<DropRun> oh_runs = runs_of(oh_jobs), coarse_runs = runs_of(coarse_jobs), sweep = runs_of(sweep_jobs);
  const DropRun& lattice = quick ? oh_runs[0] : oh_runs[2];
  std::vector<IrregularRun> irregular;
  for (size_t k : irregular_jobs) irregular.push_back({jobs[k].start, jobs[k].d});
  write_irregular_data(ctx, lattice, irregular);

  std::vector<double> h, e;
  for (const DropRun& d : sweep) { h.push_back(1.0 / d.L_over_dx); e.push_back(d.r.final_value("eps_p")); }
  const LineFit fit = fit_order(h, e);
  write_common_data(ctx, sweep, fit);
  write_oh_sweep_data(ctx, oh_runs, coarse_runs);

  // Gates.
  for (const DropRun& d : oh_runs) {
    ctx.gate(oh_gate(quick ? "quick_eps_p" : "eps_p", d.Oh), std::abs(d.r.final_value("eps_p")));
    ctx.gate(oh_gate(quick ? "quick_p_spread" : "p_spread", d.Oh), d.r.final_value("p_spread"));
    ctx.gate(oh_gate(quick ? "quick_KE_star" : "KE_star", d.Oh), d.r.final_value("KE_star"));
    if (d.Oh >= 0.0166) ctx.gate(oh_gate(quick ? "quick_u_star" : "u_star", d.Oh), d.r.final_value("u_star"));
  }
  ctx.gate(quick ? "quick_order" : "order", fit.slope);
  if (quick) ctx.gate("quick_eps_p_finest", std::abs(sweep.back().r.final_value("eps_p")));
  // Irregular starts: angular momentum at round-off, and the Laplace pressure of the lattice start.
  Conservation ci;
  double shift = 0;
  for (const IrregularRun& ir : irregular) {
    add_conservation(ci, ir.d.r);
    shift = std::max(shift, std::abs(ir.d.r.final_value("eps_p") - lattice.r.final_value("eps_p")));
  }
  ctx.gate(quick ? "quick_irregular_angular_momentum" : "irregular_angular_momentum", ci.angular);
  ctx.gate(quick ? "quick_irregular_eps_p_shift" : "irregular_eps_p_shift", shift);
  double decay = INFINITY;  // the slowest start's
  for (const IrregularRun& ir : irregular) {
    const Scene::Fluid& f = ir.d.scene.fluid;
    decay = std::min(decay, ke_decay_over_slowest_mode(ir.d.r, 0.5 * t_floor(0.0166), f.mu, f.sigma, f.rho0));
  }
  ctx.gate(quick ? "quick_irregular_ke_decay" : "irregular_ke_decay", decay);
  Conservation c;
  for (const auto* runs : {&oh_runs, &coarse_runs, &sweep})
    for (const DropRun& d : *runs) add_conservation(c, d.r);
  ctx.gate("mass", c.mass);
  ctx.gate("momentum", c.momentum);
  ctx.gate("angular_momentum", c.angular);
}
