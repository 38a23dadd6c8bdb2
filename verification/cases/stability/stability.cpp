// Hard numerical cases: the solver keeps working where it is pushed.
//   energy    inviscid square drop run long: mechanical energy never rises, KE floor kept
//   nonuniform  jittered lattice (30% of dx) and a two-size drop relax like the plain lattice
//   impact    cylinder at F = 10 into the vella_impact bath: sinks, no particle lost or leaked
//   cfl       where the free drop, the drop on a wall and the impact go unstable as the CFL grows,
//             and whether the viscous drop still comes to rest at 1.2 x the default
//   hires     square drop at L/dx = 100 (regime tier only: ~25 min on one shared core)
// Every run is one thread, in process, one at a time. Gates: verification/cases/stability/gates.toml; where each
// number comes from: verification/cases/stability/README.md. Extreme wetting (15 and 165 deg) runs in the
// contact_angle case, where the angle measurement is.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "fvpm/output.hpp"
#include "fvpm/probe_body_watch.hpp"
#include "fvpm/setup.hpp"
#include "fvpm/simulation.hpp"
#include "harness/case.hpp"
#include "harness/cfl_scan.hpp"
#include "harness/drop_data.hpp"
#include "harness/drop_energy.hpp"
#include "harness/impact_scene.hpp"
#include "harness/table.hpp"

using namespace fvpm;
using namespace fvpm::verify;

namespace {

// A drop probe's final value; NaN for a run whose scene does not enable it (the impact's bath).
double final_or_nan(const RunResult& r, const char* column) {
  const auto& c = r.probe_columns;
  return std::find(c.begin(), c.end(), column) == c.end() ? NAN : r.final_value(column);
}

constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

// One in-process run; an instability is a result here (error), not an exception.
struct Run {
  std::string tag, error;
  RunResult r;
  bool ok() const { return error.empty(); }
};

Run run(CaseContext& ctx, const Scene& s, const std::string& tag, const std::vector<double>& captures = {}) {
  Run out{tag, "", {}};
  RunOptions opt;
  opt.out_dir = ctx.data_dir() / "runs" / tag;
  opt.quiet = true;
  opt.capture_times = captures;
  try {
    out.r = run_simulation(s, opt);
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  if (out.ok())
    std::printf("  stability: %s: %d particles, %ld steps, t = %.4g s, eps_p = %.4e, KE* = %.3e, %.1f s\n", tag.c_str(),
                out.r.state.size(), out.r.steps, out.r.t_final, final_or_nan(out.r, "eps_p"),
                final_or_nan(out.r, "KE_star"), out.r.wall_seconds);
  else
    std::printf("  stability: %s: STOPPED: %s\n", tag.c_str(), out.error.c_str());
  std::fflush(stdout);
  return out;
}

// The laplace square drop: L/dx, Oh = mu / sqrt(rho sigma L), end time in nominal t*.
Scene drop_scene(const char* file, int L_over_dx, double Oh, double t_end_star) {
  Scene s = load_scene(file);
  s.drop.L_over_dx = L_over_dx;
  s.fluid.mu = Oh * std::sqrt(s.fluid.rho0 * s.fluid.sigma * s.drop.L);
  s.run.t_end = t_end_star * tau_nominal(s);
  s.run.threads = 1;
  validate_scene(s);
  return s;
}
constexpr const char* laplace_toml = FVPM_SOURCE_DIR "/verification/cases/laplace/laplace.toml";
constexpr const char* wall_toml = FVPM_SOURCE_DIR "/verification/cases/contact_angle/contact_angle.toml";

// Largest relative mass change over a run's history rows (NaN if the run stopped).
double mass_drift(const Run& run) {
  if (!run.ok()) return NaN;
  double d = 0;
  const double M0 = run.r.history.front().d.mass;
  for (const HistoryRow& h : run.r.history) d = std::max(d, std::abs(h.d.mass - M0) / M0);
  return d;
}

// ---------------------------------------------------------------- energy
// rise: max over t > 0 of (E(t) - E(0)) / E_s(0); rebound: max over t of E(t) minus
// the lowest earlier E, over E_s(0): a late gain that the initial dissipation would hide from rise.
struct EnergyResult {
  double rise = NaN, rebound = NaN, KE_late = NaN, eps_p = NaN, completed = 0;
};

// E at every captured time (rows t*, kinetic, surface, elastic, total, rise); rise and rebound into e.
Rows energy_rows(const Scene& s, const RunResult& r, EnergyResult& e) {
  Rows rows;
  const TaitEOS eos{s.fluid.rho0, s.fluid.c0, s.fluid.gamma};
  const double tau = tau_nominal(s);
  DropEnergy e0;
  double lowest = 0;
  for (const Capture& c : r.captures) {
    const DropEnergy d = drop_energy(c, r.state.R, s.fluid.sigma, eos);
    if (rows.empty()) e0 = d, lowest = d.total(), e.rebound = 0;
    const double rise = (d.total() - e0.total()) / e0.surface;
    if (!rows.empty()) e.rise = std::isnan(e.rise) ? rise : std::max(e.rise, rise);
    lowest = std::min(lowest, d.total());
    e.rebound = std::max(e.rebound, (d.total() - lowest) / e0.surface);
    rows.push_back({c.t / tau, d.kinetic, d.surface, d.elastic, d.total(), rise});
  }
  return rows;
}

EnergyResult energy_study(CaseContext& ctx, const Scene& s, double t_floor_star, Run& out) {
  const double tau = tau_nominal(s), t_end_star = s.run.t_end / tau;
  std::vector<double> captures;  // every 0.1 t*: 2,000 energy samples over t* = 200
  for (double t = 0; t <= t_end_star * (1 + 1e-12); t += 0.1) captures.push_back(t * tau);
  out = run(ctx, s, fmt::format("energy_Ldx{}", s.drop.L_over_dx), captures);
  EnergyResult e;
  const Rows rows = energy_rows(s, out.r, e);
  write_table(ctx.data_dir() / "energy.dat", {"t_star", "kinetic", "surface", "elastic", "total", "rise_over_Es0"},
              rows.empty() ? Rows{{NaN, NaN, NaN, NaN, NaN, NaN}} : rows,
              {fmt::format("inviscid square drop, L/dx = {}, CFL {}, t* in nominal tau = {:.6g} s; energies [J/m]",
                           s.drop.L_over_dx, s.run.cfl, tau)});
  Rows ke;
  for (const HistoryRow& h : out.r.history) {
    const double KE_star = out.r.value(h, "KE_star");
    ke.push_back({h.t / tau, KE_star, out.r.value(h, "eps_p")});
    if (h.t / tau >= t_floor_star) e.KE_late = std::isnan(e.KE_late) ? KE_star : std::max(e.KE_late, KE_star);
  }
  write_table(ctx.data_dir() / "energy_ke.dat", {"t_star", "KE_star", "eps_p"}, ke.empty() ? Rows{{NaN, NaN, NaN}} : ke);
  if (out.ok()) {
    e.completed = out.r.stop == StopKind::t_end ? 1.0 : 0.0;
    e.eps_p = std::abs(out.r.final_value("eps_p"));
  } else {
    e.rise = e.rebound = e.KE_late = NaN;
  }
  return e;
}

// ---------------------------------------------------------------- non-uniform particles
// KE* at the end over its largest value: how far the drop has come to rest (NaN if stopped).
double rest_ratio(const Run& run) {
  if (!run.ok()) return NaN;
  double peak = 0;
  for (const HistoryRow& h : run.r.history) peak = std::max(peak, run.r.value(h, "KE_star"));
  return run.r.final_value("KE_star") / peak;
}

// Histories, final particles and end values of the three drops, for verification/cases/stability/figures.gp.
void write_nonuniform(CaseContext& ctx, const std::vector<Run>& runs, double tau, const std::string& params) {
  std::vector<Rows> hist, shapes;
  Rows finals;
  for (const Run& r : runs) {
    Rows h, p;
    for (const HistoryRow& row : r.r.history)
      h.push_back({row.t / tau, r.r.value(row, "KE_star"), r.r.value(row, "eps_p"), r.r.value(row, "p_spread")});
    for (int i = 0; i < r.r.state.size(); ++i)
      p.push_back({r.r.state.x[i], r.r.state.y[i], r.r.state.R[i], double(r.r.geometry.free_surface[i])});
    hist.push_back(h.empty() ? Rows{{NaN, NaN, NaN, NaN}} : h);
    shapes.push_back(p.empty() ? Rows{{NaN, NaN, NaN, NaN}} : p);
    finals.push_back({double(finals.size()), r.ok() ? r.r.final_value("eps_p") : NaN,
                      r.ok() ? r.r.final_value("p_spread") : NaN, r.ok() ? r.r.final_value("KE_star") : NaN,
                      rest_ratio(r)});
  }
  const std::vector<std::string> names{"lattice", "jittered", "two_size"};
  write_blocks(ctx.data_dir() / "nonuniform_history.dat", {"t_star", "KE_star", "eps_p", "p_spread"}, hist, {params}, names);
  write_blocks(ctx.data_dir() / "nonuniform_final.dat", {"x", "y", "R", "free_surface"}, shapes, {params}, names);
  write_table(ctx.data_dir() / "nonuniform.dat", {"run", "eps_p", "p_spread", "KE_star", "rest_ratio"}, finals, {params});
}

// The plain lattice, the jittered lattice and the two-size drop, in that order.
std::vector<Run> nonuniform_study(CaseContext& ctx, int L_over_dx, double t_end_star) {
  // R/dx = 1.2 for all three: the jittered lattice needs >= 1/sqrt2 + sqrt2 0.3 = 1.13 to stay
  // covered (scene.cpp), and the reference differs from it only in the arrangement.
  const double Oh = ctx.reference_value("nonuniform_Oh"), jitter = ctx.reference_value("jitter");
  Scene lattice = drop_scene(laplace_toml, L_over_dx, Oh, t_end_star);
  lattice.kernel.R_over_dx = 1.2;
  Scene jittered = lattice;
  jittered.drop.jitter = jitter;
  jittered.drop.seed = 1;
  Scene two_size = lattice;
  two_size.initial.from = write_two_size_cloud(ctx.data_dir() / "two_size_cloud.csv", lattice, 1.0, 1.4);  // mean R/dx 1.2
  for (Scene* s : {&lattice, &jittered, &two_size}) validate_scene(*s);
  std::vector<Run> runs{run(ctx, lattice, "lattice"), run(ctx, jittered, "jittered"), run(ctx, two_size, "two_size")};
  write_nonuniform(ctx, runs, tau_nominal(lattice),
                   fmt::format("L/dx = {}, Oh = {}, R/dx = 1.2 (two sizes: 1.0 and 1.4), jitter {} dx, t* = {}",
                               L_over_dx, Oh, jitter, t_end_star));
  return runs;
}

double eps_ratio(const Run& run, const Run& ref) {
  if (!run.ok() || !ref.ok()) return NaN;
  return std::abs(run.r.final_value("eps_p")) / std::abs(ref.r.final_value("eps_p"));
}

// ---------------------------------------------------------------- impact
struct ImpactCheck {
  double sinks = 0, lost = NaN, min_distance = NaN, mass = NaN;
  CflProbe probe;  // the same run as a probe of the impact's CFL scan (at the default CFL)
};

// Particles of the final state that are finite, on the fluid side of every wall and outside the
// body (at its final centre), against the particles the lattice started with.
double particles_lost(const Scene& s, const RunResult& r) {
  const int n0 = make_drop_lattice(s).size();
  int inside = 0;
  for (int i = 0; i < r.state.size(); ++i) {
    const double x = r.state.x[i], y = r.state.y[i];
    bool ok = std::isfinite(x) && std::isfinite(y) && std::hypot(x - r.state.body[0], y - r.state.body[1]) > s.body.radius;
    for (const Scene::WallSpec& w : s.walls)
      ok = ok && (x - w.point_x) * w.normal_x + (y - w.point_y) * w.normal_y > 0.0;
    inside += ok;
  }
  return double(n0 - inside);
}

ImpactCheck impact_study(CaseContext& ctx, const Impact& in, const std::string& tag) {
  const Scene s = impact_scene(in);
  const Run out = run(ctx, s, tag);
  ImpactCheck c;
  c.probe = CflProbe{s.run.cfl, out.ok(), out.r.steps, out.r.wall_seconds, out.error,
                     out.ok() ? out.r.t_final : NaN, body_outcome(out.r)};
  Rows rows;
  const double dx = lattice_spacing(s);
  for (const HistoryRow& h : out.r.history)
    rows.push_back({h.t, -h.body_centre.y(), -h.body_velocity.y(), h.d.min_wall_distance / dx,
                    std::abs(h.d.mass / out.r.history.front().d.mass - 1.0)});
  write_table(ctx.data_dir() / (tag + ".dat"), {"t", "minus_body_y", "minus_body_v", "min_solid_distance_over_dx", "mass_drift"},
              rows.empty() ? Rows{{NaN, NaN, NaN, NaN, NaN}} : rows,
              {fmt::format("W = {}, F = {}, 2r/dx = {}, bath {} x {} l_c, c0 = {}: outcome {}", in.W, in.F, in.two_r_over_dx,
                           in.width, in.depth, s.fluid.c0, out.ok() ? body_outcome(out.r) : "stopped")});
  if (!out.ok()) return c;
  c.sinks = body_outcome(out.r) == "sinks" ? 1.0 : 0.0;
  c.lost = particles_lost(s, out.r);
  c.min_distance = std::numeric_limits<double>::infinity();
  for (const HistoryRow& h : out.r.history) c.min_distance = std::min(c.min_distance, h.d.min_wall_distance / dx);
  c.mass = mass_drift(out);
  return c;
}

// ---------------------------------------------------------------- CFL
// resolution: per scan, L/dx of a drop or 2r/dx of the impact.
void write_cfl(CaseContext& ctx, const std::vector<CflScan>& scans, const std::vector<int>& resolution) {
  std::vector<Rows> blocks;
  std::vector<std::string> names;
  for (const CflScan& sc : scans) {
    Rows rows;
    const auto def = std::find_if(sc.probes.begin(), sc.probes.end(), [&](const CflProbe& p) { return p.cfl == sc.cfl_default; });
    for (const CflProbe& p : sc.probes) {
      const double same = !p.stable || def == sc.probes.end() || !def->stable ? NaN : p.outcome == def->outcome ? 1.0 : 0.0;
      rows.push_back({p.cfl, p.cfl / sc.cfl_default, p.stable ? 1.0 : 0.0, double(p.steps), p.wall_seconds,
                      p.stable ? p.t_final : NaN, same});
    }
    std::sort(rows.begin(), rows.end());
    blocks.push_back(rows);
    names.push_back(sc.name);
  }
  write_blocks(ctx.data_dir() / "cfl_scan.dat",
               {"cfl", "cfl_over_default", "stable", "steps", "wall_s", "t_final", "same_outcome"}, blocks,
               {"stable = 1: reached t_end (impact: the float/sink decision); 0: stopped by the instability check (fvpm "
                "run exit 4)",
                "t_final [s]: end of a stable run; same_outcome: 1 when its float/sink outcome is the default CFL's "
                "(drops: always), NaN when unstable"},
               names);
  Rows margins;
  for (std::size_t k = 0; k < scans.size(); ++k) {
    const CflScan& sc = scans[k];
    margins.push_back({sc.cfl_default, sc.stable_max(), std::isinf(sc.unstable_min()) ? NaN : sc.unstable_min(),
                       double(resolution.at(k))});
  }
  write_table(ctx.data_dir() / "cfl_margin.dat", {"cfl_default", "stable_max", "unstable_min", "resolution"}, margins,
              {"one row per block of cfl_scan.dat; resolution: L/dx of a drop, 2r/dx of the impact",
               "unstable_min NaN: no probe up to the largest allowed CFL (1) went unstable (full-tier impact: only "
               "the default and 1.2 x default ran)"});
}

// CFL at rest: the scans stop at t* = 2, but a drop on its way to rest meets a slower instability
// (the drop relaxes, then a mode grows back to KE* ~ 1e-5 and p_spread ~ 0.1: README.md, "CFL
// limit"). So the viscous drops of the laplace case, at L/dx = 10 where that edge is lowest, run to
// the laplace end times at margin x default and must reach the viscous floor. Returns max KE* at the end.
double rest_at_margin(CaseContext& ctx, double margin) {
  Rows rows;
  double worst = 0;
  for (const double Oh : {0.0166, 0.166}) {
    Scene s = drop_scene(laplace_toml, 10, Oh, Oh > 0.1 ? 32.0 : 10.0);
    s.run.cfl *= margin;
    const Run r = run(ctx, s, fmt::format("rest_Oh{}", Oh));
    const double KE = r.ok() ? r.r.final_value("KE_star") : NaN;
    worst = std::isnan(KE) || std::isnan(worst) ? NaN : std::max(worst, KE);
    rows.push_back({Oh, s.run.cfl, r.ok() ? 1.0 : 0.0, KE, r.ok() ? r.r.final_value("p_spread") : NaN});
  }
  write_table(ctx.data_dir() / "cfl_rest.dat", {"Oh", "cfl", "stable", "KE_star_end", "p_spread_end"}, rows,
              {fmt::format("square drop, L/dx = 10, at {} x the default CFL, to t* = 10 (Oh = 0.0166) and 32 (0.166)", margin)});
  return worst;
}

// Impact (full tier): W = 0.36, F = 10 in the vella_impact bath (4 x 2.5 l_c, 2r/dx = 8, the half
// x > 0 on a symmetry line: 2,000 particles). At 2r/dx = 6 in a 3 x 2.2 bath F = 10 only just
// sinks, and whether depends on the lattice's alignment with the axis (README.md, "Violent
// impact"), so that is no margin for a gate.
// Its CFL scan runs the same scene to the float/sink decision (near the limit the instability
// stops come late, so a shorter window would miss them): the full tier adds only the 1.2 x
// default probe (the default probe is the impact run itself), the regime tier the rest of the
// scan (CFL 1 and four bisection steps). Appends the scan and its resolution.
ImpactCheck impact_with_cfl_scan(CaseContext& ctx, double margin, std::vector<CflScan>& scans, std::vector<int>& resolution) {
  Impact in;
  in.F = 10.0;
  const ImpactCheck imp = impact_study(ctx, in, "impact_F10");
  const Scene s = impact_scene(in);
  CflScan impact_cfl{"impact", s.run.cfl, {imp.probe, cfl_probe("impact", s, margin * s.run.cfl)}};
  if (ctx.regime()) impact_cfl = scan_cfl("impact", s, margin, 1.0, 4, impact_cfl.probes);
  scans.push_back(impact_cfl);
  resolution.push_back(in.two_r_over_dx);
  return imp;
}

// High resolution (regime tier): L/dx = 100, Oh = 0.0166, to t* = 2.5 (reference value).
Run hires_run(CaseContext& ctx) {
  const Scene s = drop_scene(laplace_toml, 100, 0.0166, ctx.reference_value("hires_t_star"));
  Run hires = run(ctx, s, "hires_Ldx100");
  Rows rows;
  for (const HistoryRow& h : hires.r.history)
    rows.push_back({h.t / tau_nominal(s), hires.r.value(h, "KE_star"), hires.r.value(h, "eps_p"),
                    hires.r.value(h, "p_spread")});
  write_table(ctx.data_dir() / "hires.dat", {"t_star", "KE_star", "eps_p", "p_spread"},
              rows.empty() ? Rows{{NaN, NaN, NaN, NaN}} : rows, {"square drop, L/dx = 100, Oh = 0.0166"});
  return hires;
}

}  // namespace

FVPM_CASE(stability, "hard cases: long inviscid run, non-uniform particles, violent impact, CFL limit, L/dx = 100") {
  const bool quick = ctx.quick();
  const std::string q = quick ? "quick_" : "";

  // Energy: inviscid drop, L/dx = 8 to t* = 20 (quick) or L/dx = 10 to t* = 200 (full).
  Run energy_run;
  const EnergyResult en = energy_study(ctx, drop_scene(laplace_toml, quick ? 8 : 10, 0.0, quick ? 20.0 : 200.0),
                                       ctx.reference_value("t_floor_star"), energy_run);

  // Non-uniform particles at Oh = 0.0166: L/dx = 10 (quick) or 20, to t* = 5.
  const std::vector<Run> nu = nonuniform_study(ctx, quick ? 10 : 20, 5.0);

  // CFL limit: the free inviscid drop and the drop on a wall (theta_e = 80, Oh = 0.05), L/dx = 10
  // (quick) or 16, to t* = 2 (the unstable runs stop within t* ~ 0.4).
  const double margin = ctx.reference_value("cfl_margin");
  const int n_cfl = quick ? 10 : 16;
  const double t_cfl = 2.0;
  std::vector<CflScan> scans{scan_cfl("free_drop", drop_scene(laplace_toml, n_cfl, 0.0, t_cfl), margin, 1.0, 4),
                             scan_cfl("drop_on_wall", drop_scene(wall_toml, n_cfl, 0.05, t_cfl), margin, 1.0, 4)};
  std::vector<int> cfl_resolution{n_cfl, n_cfl};

  ImpactCheck imp;
  if (!quick) imp = impact_with_cfl_scan(ctx, margin, scans, cfl_resolution);
  write_cfl(ctx, scans, cfl_resolution);
  const double rest_KE = rest_at_margin(ctx, margin);

  Run hires;
  if (ctx.regime()) hires = hires_run(ctx);

  // ---- gates ----
  ctx.gate(q + "energy_completed", en.completed);
  ctx.gate(q + "energy_rise", en.rise);
  ctx.gate(q + "energy_rebound", en.rebound);
  ctx.gate(q + "KE_star_late", en.KE_late);
  ctx.gate(q + "eps_p_long_run", en.eps_p);
  ctx.gate(q + "jitter_eps_p_ratio", eps_ratio(nu[1], nu[0]));
  ctx.gate(q + "two_size_eps_p_ratio", eps_ratio(nu[2], nu[0]));
  ctx.gate(q + "jitter_relaxed", rest_ratio(nu[1]));
  ctx.gate(q + "two_size_relaxed", rest_ratio(nu[2]));
  double mass = mass_drift(energy_run);
  for (const Run& r : nu) mass = std::max(mass, mass_drift(r));
  ctx.gate(q + "mass", mass);
  for (const CflScan& sc : scans) ctx.gate(q + "cfl_margin_" + sc.name, sc.stable_max() / sc.cfl_default);
  ctx.gate(q + "cfl_margin_rest_KE_star", rest_KE);
  if (!quick) {
    ctx.gate("impact_sinks", imp.sinks);
    ctx.gate("impact_particles_lost", imp.lost);
    ctx.gate("impact_min_solid_distance", imp.min_distance);
    ctx.gate("impact_mass", imp.mass);
  }
  if (ctx.regime()) {
    ctx.gate("hires_eps_p", hires.ok() ? std::abs(hires.r.final_value("eps_p")) : NaN);
    ctx.gate("hires_mass", mass_drift(hires));
  }
}
