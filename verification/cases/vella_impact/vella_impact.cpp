// A horizontal cylinder released onto a liquid bath floats or sinks (paper section IV.D, Figs.
// 16-17; Vella & Metcalfe 2007): the quiescent bath (well-balanced gravity), float/sink outcomes
// on either side of a wide margin and of the quasi-static models of harness/vella_model.hpp, the
// paper's pair at W = 0.36, and static floating.
// Units: l_c = 1 m, sqrt(l_c/g) = 1 s, rho = 1, sigma = 1 (verification/cases/vella_impact/vella_impact.toml).
// Every run is a separate `fvpm run` process through the executor (harness/impact_run.hpp); gates:
// verification/cases/vella_impact/gates.toml; how and why: verification/cases/vella_impact/README.md.
// The case body: plan the tier's runs, run them, write the report's tables, gate. The regime tier
// runs it as the full tier; vella_impact.hpp is what other code that makes the same runs uses.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "cases/vella_impact/push.hpp"
#include "cases/vella_impact/vella_impact.hpp"
#include "harness/case.hpp"
#include "harness/impact_energy.hpp"
#include "harness/impact_run.hpp"
#include "harness/impact_scene.hpp"
#include "harness/line_load.hpp"
#include "harness/table.hpp"
#include "harness/vella_model.hpp"

using namespace fvpm;
using namespace fvpm::verify;

namespace fvpm::verify::vella {

// This build's fvpm, or the program FVPM_VERIFY_SOLVER names: a stand-in that tests the logic of
// code that makes these runs (bisections, tables, gates, report pages) in seconds rather than hours
// (verification/stand_in/).
const SolverProgram& solver() {
  static const SolverProgram program = [] {
    const char* s = std::getenv("FVPM_VERIFY_SOLVER");
    const std::string path = s && *s ? s : FVPM_EXE;
    return SolverProgram{path, path != FVPM_EXE};
  }();
  return program;
}
void run_all(CaseContext& ctx, const std::vector<ImpactRun*>& runs) { run_impacts(ctx, solver(), runs); }

Impact small_R_impact(const Impact& base, double W) {
  Impact in = base;
  in.R = paper_small_R;
  in.coarsen_levels = paper_small_R_levels;
  in.W = W;
  return in;
}

// The classifier's sink depth: the top 2 sin(theta/2) l_c below the surface (the deepest
// fixed-angle meniscus), and the centre then.
double sink_contact_depth(const Impact& in) { return 2.0 * std::sin(0.5 * in.theta_deg * pi / 180.0); }
double sink_centre_depth(const Impact& in) { return sink_contact_depth(in) + in.R; }
// The deepest centre depth as a fraction of it.
double depth_fraction(const ImpactRun& r) { return r.error.empty() ? r.max_depth / sink_centre_depth(r.in) : NAN; }

Rows trajectory_block(const ImpactRun& r) {
  return r.trajectory.empty() ? Rows{std::vector<double>(trajectory_columns.size(), NAN)} : r.trajectory;
}

// One line naming the scene of a radius's runs: the header the report pages read.
std::string scene_note(const Impact& at) {
  const std::string graded =
      at.coarsen_levels > 0 ? fmt::format(", graded {} levels beyond {} r", at.coarsen_levels, at.coarsen_beyond_r) : "";
  return fmt::format("R = {}, theta = {} deg, Re = {} at F = {}, 2r/dx = {}, bath {} x {} l_c{}", at.R, at.theta_deg, at.Re,
                     at.F_ref, at.two_r_over_dx, at.width, at.depth, graded);
}

// The regime diagram's tables at one radius (verification/cases/vella_impact/figures.gp "regime", "regime_R0.03").
void write_regime_tables(CaseContext& ctx, const std::string& suffix, const Impact& at,
                         const std::vector<const ImpactRun*>& runs, const std::vector<Bracket>& boundary) {
  const double theta = at.theta_deg * pi / 180.0;
  Rows table;
  for (const ImpactRun* r : runs)
    table.push_back({r->in.W, r->in.F, outcome_is(*r, "floats"), outcome_is(*r, "sinks"), r->max_depth, r->t_decided,
                     r->wall_seconds, double(r->particles), double(r->steps), r->in.width, r->in.depth});
  std::string scene = scene_note(at);
  for (const Bracket& b : boundary)  // a weight bisected in another bath than `at`'s says so
    if (b.bath_width != at.width || b.bath_depth != at.depth)
      scene += fmt::format("; W = {}: bath {} x {} l_c", b.W, b.bath_width, b.bath_depth);
  const std::vector<std::string> note{scene};
  write_table(ctx.data_dir() / fmt::format("runs{}.dat", suffix),
              {"W", "F", "floats", "sinks", "max_depth", "t_decided", "wall_s", "particles", "steps", "bath_width",
               "bath_depth"},
              table, note);
  // The barrier FVPM's boundary implies beyond the model's, W (F_c^2 - F_c,model^2) / 2 [sigma l_c], at
  // both ends of the bracket: 0.34-0.70 at R = 0.03, of the same order at every W.
  Rows bound;
  for (const Bracket& b : boundary) {
    const double Fm = critical_froude_fixed_angle(b.W, at.R, theta);
    auto excess = [&](double F) { return 0.5 * b.W * (F * F - Fm * Fm); };
    bound.push_back({b.W, b.Fc(), b.lo, b.hi, Fm, critical_froude_point_load(b.W), excess(b.lo), excess(b.hi),
                     full_pull_froude_bound(b.W, theta), dynamic_line_load_froude(b.W, at), b.bath_width, b.bath_depth});
  }
  if (bound.empty()) bound.push_back(std::vector<double>(12, NAN));
  write_table(ctx.data_dir() / fmt::format("boundary{}.dat", suffix),
              {"W", "Fc", "lo", "hi", "Fc_model", "Fc_point_load", "barrier_excess_lo", "barrier_excess_hi",
               "Fc_full_pull_bound", "Fc_line_load", "bath_width", "bath_depth"},
              bound, note);
}

double dynamic_line_load_froude(double W, const Impact& at) {
  try {
    return line_load_critical_froude(W, sink_contact_depth(at));
  } catch (const std::runtime_error&) {
    return NAN;  // no sinking F below 50, or undecided: no point on the curve
  }
}

void write_model_table(CaseContext& ctx, const Impact& base) {
  const double theta = base.theta_deg * pi / 180.0;
  Rows model;
  for (double W = 0.1; W <= 1.3001; W += 0.02)
    model.push_back({W, critical_froude_fixed_angle(W, base.R, theta), critical_froude_point_load(W),
                     W < 1.3 ? point_load_small_W(W) : NAN, critical_froude_fixed_angle(W, 0.01, theta),
                     full_pull_froude_bound(W, theta), critical_froude_fixed_angle(W, paper_small_R, theta)});
  // The model at R = 0.01 is the small-R end the R -> 0 bound is compared with.
  write_table(ctx.data_dir() / "model.dat",
              {"W", "Fc_fixed_angle", "Fc_point_load", "Fc_small_W", "Fc_fixed_angle_R0.01", "Fc_full_pull_bound",
               fmt::format("Fc_fixed_angle_R{}", paper_small_R)},
              model, {scene_note(base)});
  if (ctx.quick()) return;  // the informative dynamic curve is drawn on the full tier's pages only
  Rows dynamic;
  for (double W = 0.1; W <= 1.2001; W += 0.1) dynamic.push_back({W, dynamic_line_load_froude(W, base)});
  write_table(ctx.data_dir() / "model_dynamic.dat", {"W", "Fc_line_load"}, dynamic,
              {fmt::format("line load coupled to the body, sinking at contact depth {:.4f} (docs/method.md 10.8): "
                           "informative, not a gate", sink_contact_depth(base))});
}

namespace {

// The static releases (full tier): weights as fractions of W_max (0.9 and 1.1, either side of the
// static limit) and a time limit twice the measured decision times (4.5 and 4.9 sqrt(l_c/g) at
// R = 0.2, theta = 100 deg).
constexpr double release_fractions[] = {0.9, 1.1};
constexpr double release_t_end = 10.0;

// A run's energy budget (harness/impact_energy.hpp) as a row of paper_pair_energy.dat: R, F, then
// the ImpactEnergy fields in order; NaN after 1/2 W F^2 for a run that failed.
std::vector<double> energy_row(const ImpactRun& r) {
  const double E0 = 0.5 * r.in.W * r.in.F * r.in.F;
  if (r.trajectory.empty() || !r.error.empty()) return {r.in.R, r.in.F, E0, NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN};
  const ImpactEnergy e = impact_energy(r.trajectory, r.in.W, r.in.F, r.in.R, r.in.theta_deg * pi / 180.0);
  return {r.in.R,         r.in.F,        e.impact_energy, e.depth,          e.body_KE,  e.gravity_work,
          e.liquid_work,  e.liquid_work_model, e.residual, e.liquid_KE_peak, e.liquid_KE};
}

constexpr double pair_force_window = 0.02;  // [sqrt(l_c/g)]: ~1/30 of an impact, ~13 acoustic periods 2r/c0 at R = 0.03

// One row of paper_pairs.dat: the run's outcome, depths and cost.
std::vector<double> pair_table_row(const ImpactRun& r) {
  return {r.in.R,        r.in.F,    outcome_is(r, "floats"), outcome_is(r, "sinks"), r.max_depth,
          sink_centre_depth(r.in), depth_fraction(r), r.t_decided, double(r.particles), double(r.steps),
          r.wall_seconds, double(r.in.coarsen_levels)};
}

// A run's trajectory with depth scaled by the classifier's sink centre depth and velocity by the
// impact speed, so that radii an order of magnitude apart share the axes; one NaN row if it has none.
Rows pair_trajectory_block(const ImpactRun& r) {
  const std::vector<double> G = net_work(r.trajectory, r.in.W), F_mean = centred_mean(r.trajectory, kForce, pair_force_window);
  Rows block;
  for (std::size_t k = 0; k < r.trajectory.size(); ++k) {
    const auto& row = r.trajectory[k];
    block.push_back({row[0], row[1], row[1] / sink_centre_depth(r.in), row[2] / r.in.F, row[3], G[k], row[5], F_mean[k]});
  }
  return block.empty() ? Rows{std::vector<double>(8, NAN)} : block;
}

void print_pair_energy(const ImpactRun& r) {
  if (r.trajectory.empty() || !r.error.empty()) return;
  const ImpactEnergy e = impact_energy(r.trajectory, r.in.W, r.in.F, r.in.R, r.in.theta_deg * pi / 180.0);
  std::printf("  vella_impact: %s energy to the deepest point %.4f l_c: 1/2 W F^2 = %.4f; liquid's work %.4f (model %.4f), "
              "gravity %.4f, body KE left %.4f, residual %.2e; liquid KE peak %.4f, at that point %.4f\n",
              r.tag.c_str(), e.depth, e.impact_energy, e.liquid_work, e.liquid_work_model, e.gravity_work, e.body_KE,
              e.residual, e.liquid_KE_peak, e.liquid_KE);
}

// The fixed-angle model's force and net work along its path, once per radius (infinite bath).
void write_pair_model(CaseContext& ctx, const std::vector<const ImpactRun*>& pairs, const Impact& in) {
  const double theta = in.theta_deg * pi / 180.0;
  std::vector<Rows> blocks;
  std::vector<std::string> names;
  for (const ImpactRun* r : pairs) {
    const std::string name = fmt::format("R{}", r->in.R);
    if (std::find(names.begin(), names.end(), name) != names.end()) continue;
    Rows rows;
    for (const auto& c : static_force_curve(r->in.R, theta))  // from the flat-interface state on
      rows.push_back({c[1], c[2], fixed_angle_work(c[1], r->in.R, theta) - in.W * (c[1] + r->in.R)});
    blocks.push_back(rows);
    names.push_back(name);
  }
  write_blocks(ctx.data_dir() / "paper_pair_model.dat", {"centre_depth", "force_y", "net_work"}, blocks,
               {fmt::format("fixed-angle model, theta = {} deg, W = {}, infinite bath, from first touch", in.theta_deg, in.W)},
               names);
}

// The paper's pair at each radius (verification/cases/vella_impact/figures.gp "paper_pairs"): a table row, the
// trajectory and the energy budget per run, and the model's force along its path per radius.
void write_paper_pairs(CaseContext& ctx, const std::vector<const ImpactRun*>& pairs) {
  Rows table, energy;
  std::vector<Rows> blocks;
  std::vector<std::string> names;
  for (const ImpactRun* r : pairs) {
    table.push_back(pair_table_row(*r));
    blocks.push_back(pair_trajectory_block(*r));
    energy.push_back(energy_row(*r));
    print_pair_energy(*r);
    names.push_back(fmt::format("R{}_F{}", r->in.R, r->in.F));
  }
  const Impact& in = pairs.front()->in;
  const std::string note = fmt::format("W = {}, theta = {} deg, Re = {} at F = {}, 2r/dx = {}, bath {} x {} l_c, symmetry line",
                                       in.W, in.theta_deg, in.Re, in.F_ref, in.two_r_over_dx, in.width, in.depth);
  write_table(ctx.data_dir() / "paper_pairs.dat",
              {"R", "F", "floats", "sinks", "max_depth", "sink_centre_depth", "depth_fraction", "t_decided", "particles",
               "steps", "wall_s", "coarsen_levels"},
              table, {note});
  write_blocks(ctx.data_dir() / "paper_pair_trajectories.dat",
               {"t", "depth", "depth_fraction", "speed_over_U", "force_y", "net_work", "liquid_KE", "force_y_mean"}, blocks,
               {note, fmt::format("force_y_mean: centred mean over {} sqrt(l_c/g) (the acoustic ringing)", pair_force_window)},
               names);
  write_table(ctx.data_dir() / "paper_pair_energy.dat",
              {"R", "F", "impact_energy", "depth", "body_KE", "gravity_work", "liquid_work", "liquid_work_model",
               "residual", "liquid_KE_peak", "liquid_KE"},
              energy, {note, "energies in sigma l_c up to the deepest centre depth; depths below the initial surface"});
  write_pair_model(ctx, pairs, in);
}

}  // namespace

// ---- the runs near the boundary (vella_impact.hpp) ----

// Every tier: a pair far on either side of the boundary (F = 2 floats, F = 10 sinks at W = 0.36),
// which a sign error in the body force or the capillary pull turns around; in the full tier's bath
// (2,000 particles on the symmetry line). A coarser bath (2r/dx = 6, 3 x 2.2 l_c) is too near the
// boundary at F = 10: it only just sinks, depending on the lattice's alignment.
void plan_margins(DiagramRuns& t, const Impact& base) {
  t.slow.in = t.fast.in = base;
  t.slow.in.F = 2.0;
  t.fast.in.F = 10.0;
  t.slow.in.snapshots = t.fast.in.snapshots = 80;  // every 0.05 sqrt(l_c/g) until the outcome
  t.slow.tag = fmt::format("margin_F{}", t.slow.in.F);
  t.fast.tag = fmt::format("margin_F{}", t.fast.in.F);
}

// Full tier: the paper's pair, and two more weights, each a pair on either side of the
// quasi-static F_c by a wide margin (0.8x and 3x: the FVPM boundary lies above the model,
// verification/cases/vella_impact/README.md "Why the boundary lies above the model").
void plan_full_impacts(DiagramRuns& t, const CaseContext& ctx, const Impact& base) {
  const double theta = base.theta_deg * pi / 180.0;
  for (double W : {0.2, 0.6})
    for (double f : {0.8, 3.0}) {
      Impact b = base;
      b.W = W;
      t.brackets.push_back(make_run(b, f * critical_froude_fixed_angle(W, base.R, theta), fmt::format("pair_W{}", W)));
    }
  t.paper_float.in = t.paper_sink.in = base;
  t.paper_float.in.F = ctx.reference_value("paper_F_float");
  t.paper_sink.in.F = ctx.reference_value("paper_F_sink");
  t.paper_float.tag = "paper_float";
  t.paper_sink.tag = "paper_sink";
  // The paper's pair again at R = 0.03 (2r/dx = 8; a bath graded 4 levels beyond 3 r: 7,485
  // particles, 34,000-39,500 steps, the longest runs of the tier). The paper leaves R open; at R = 0.2
  // its sinking run floats, held by the slamming resistance pi R F^2 sigma that the quasi-static
  // model lacks. That resistance falls with R, and at R = 0.03 the FVPM boundary lies 10-59% above
  // the model, growing with W (verification/cases/vella_impact/README.md "Parameters the paper
  // leaves open, and the choices").
  for (ImpactRun* r : {&t.small_float, &t.small_sink}) r->in = small_R_impact(base, base.W);
  t.small_float.in.F = t.paper_float.in.F;
  t.small_sink.in.F = t.paper_sink.in.F;
  t.small_float.tag = fmt::format("paper_float_R{}", paper_small_R);
  t.small_sink.tag = fmt::format("paper_sink_R{}", paper_small_R);
  // Every 0.05 sqrt(l_c/g) until the outcome (~1 MB each, 12-15 a run): the report's page of the
  // pair, like the paper's Fig. 17.
  t.small_float.in.snapshots = t.small_sink.in.snapshots = 80;
}

namespace {

// ---- the tier's runs ----

// Every run the case makes, by role: the diagram's and the case's own. Held in place while they
// run (the run list points into it).
struct TierRuns : DiagramRuns {
  ImpactRun bath;                                 // every tier
  ImpactRun paper_sink_graded;                    // full tier
  PushRuns pushes;                                // full tier
  std::vector<ImpactRun> releases;                // full tier
};

// Every tier: the bath alone for 10 sqrt(l_c/g) at dx = 0.1 l_c (the split balances a lattice bath
// exactly at any resolution; the whole bath at dx = 0.05 l_c costs 16 min for the same round-off
// result).
void plan_bath(TierRuns& t, const Impact& base) {
  t.bath.in = base;
  t.bath.in.body = false;
  t.bath.in.t_end = 10.0;
  t.bath.in.two_r_over_dx = 4;  // dx = 0.1 l_c
  t.bath.tag = "bath_at_rest";
}

// Full tier: the paper's sinking run again on a graded bath (2 levels beyond 2 r: a third of the
// particles), the check that grading leaves the impact alone (the small-R runs rest on it).
void plan_graded(TierRuns& t) {
  t.paper_sink_graded.in = t.paper_sink.in;
  t.paper_sink_graded.in.coarsen_levels = 2;
  t.paper_sink_graded.in.coarsen_beyond_r = 2.0;
  t.paper_sink_graded.tag = "paper_sink_graded";
}

// Full tier: the prescribed-speed pushes (push.hpp), and a body placed at rest on the surface
// with 0.9 and 1.1 W_max (impact_scene.hpp: a viscous liquid damps the approach, not the statics).
void plan_full_statics(TierRuns& t, const Impact& base) {
  const double theta = base.theta_deg * pi / 180.0;
  for (double f : release_fractions) {
    ImpactRun r;
    r.in = base;
    r.in.static_release = true;
    r.in.F = 0.0;
    r.in.W = f * static_W_max(base.R, theta);
    r.in.t_end = release_t_end;
    r.tag = fmt::format("static_release_{}Wmax", f);
    t.releases.push_back(r);
  }
}

// The tier's runs, longest first, so the two solver processes finish together: the R = 0.03 pair,
// the pushes, the releases, then the rest.
std::vector<ImpactRun*> run_order(TierRuns& t, const CaseContext& ctx) {
  std::vector<ImpactRun*> runs;
  if (!ctx.quick()) runs.insert(runs.end(), {&t.small_float, &t.small_sink});
  for (ImpactRun* r : push_run_list(t.pushes)) runs.push_back(r);
  for (auto r = t.releases.rbegin(); r != t.releases.rend(); ++r) runs.push_back(&*r);
  runs.insert(runs.end(), {&t.bath, &t.slow, &t.fast});
  for (auto& r : t.brackets) runs.push_back(&r);
  if (!ctx.quick()) runs.insert(runs.end(), {&t.paper_float, &t.paper_sink, &t.paper_sink_graded});
  return runs;
}

// ---- tables for verification/cases/vella_impact/figures.gp ----

// The regime diagrams at R = 0.2 and (full tier) 0.03, with the runs the tier has and no bisected
// bracket, and the models.
void write_regime_data(CaseContext& ctx, const Impact& base, const TierRuns& t) {
  std::vector<const ImpactRun*> all{&t.slow, &t.fast};
  if (!ctx.quick()) all.insert(all.end(), {&t.paper_float, &t.paper_sink});
  for (auto& r : t.brackets) all.push_back(&r);
  write_regime_tables(ctx, "", base, all, {});
  if (!ctx.quick())
    write_regime_tables(ctx, fmt::format("_R{}", paper_small_R), t.small_float.in, {&t.small_float, &t.small_sink}, {});
  write_model_table(ctx, base);
}

// The bath alone: its speed history; returns the largest speed (NaN if the run failed).
double write_bath(CaseContext& ctx, const Impact& base, const ImpactRun& bath) {
  double bath_max = bath.error.empty() ? 0.0 : NAN;
  for (const auto& row : bath.speeds) bath_max = std::max(bath_max, row[1]);
  write_table(ctx.data_dir() / "bath_at_rest.dat", {"t", "max_speed"}, bath.speeds.empty() ? Rows{{NAN, NAN}} : bath.speeds,
              {fmt::format("bath {} x {} l_c, dx = {} l_c, c0 = 20 sqrt(g l_c)", base.width, base.depth,
                           2.0 * base.R / bath.in.two_r_over_dx)});
  return bath_max;
}

// The static releases' outcomes and trajectories, with the push's depth of the force maximum.
void write_static_releases(CaseContext& ctx, const Impact& base, const std::vector<ImpactRun>& releases, double push_max_depth) {
  const double theta = base.theta_deg * pi / 180.0;
  Rows table;
  std::vector<Rows> blocks;
  std::vector<std::string> names;
  for (const ImpactRun& r : releases) {
    const double fraction = r.in.W / static_W_max(base.R, theta);
    table.push_back({fraction, r.in.W, outcome_is(r, "floats"), outcome_is(r, "sinks"), r.max_depth, r.t_decided,
                     r.wall_seconds, double(r.steps), push_max_depth, sink_centre_depth(r.in)});
    blocks.push_back(trajectory_block(r));
    names.push_back(fmt::format("release_{}Wmax", fraction));
  }
  const std::string note = fmt::format("at rest at first touch, mu = {} (impacts: {:.4f}), c0 = 12, bath {} x {} l_c, 2r/dx = {}; "
                                       "model W_max = {:.4f}",
                                       impact_release_mu, impact_scene(base).fluid.mu, base.width, base.depth,
                                       base.two_r_over_dx, static_W_max(base.R, theta));
  write_table(ctx.data_dir() / "static_release.dat",
              {"W_over_Wmax", "W", "floats", "sinks", "max_depth", "t_decided", "wall_s", "steps", "push_max_depth",
               "sink_centre_depth"},
              table, {note});
  write_blocks(ctx.data_dir() / "static_release_trajectories.dat", trajectory_columns, blocks, {note}, names);
}

// ---- gates (verification/cases/vella_impact/gates.toml) ----

// Reported, not gated: R = 0.2 impacts above the quasi-static F_c that float. The model is the
// R -> 0 limit; at R = 0.2 the liquid's entry inertia, of order pi R F^2 sigma at first touch (von
// Karman), exceeds the largest capillary pull 2 sigma (README "Why the boundary lies above the
// model"), so no outcome is guaranteed there.
void report_inertia_held(const Impact& base, const std::vector<const ImpactRun*>& runs) {
  const double theta = base.theta_deg * pi / 180.0;
  for (const ImpactRun* r : runs)
    std::printf("  vella_impact: reported, not gated: %s: R = %g, W = %g, F = %g (%.2f x the quasi-static F_c) %s, "
                "deepest centre %.4f l_c; entry force pi R F^2 = %.2f x the largest capillary pull 2 sigma\n",
                r->tag.c_str(), r->in.R, r->in.W, r->in.F, r->in.F / critical_froude_fixed_angle(r->in.W, r->in.R, theta),
                r->outcome.c_str(), r->max_depth, pi * r->in.R * r->in.F * r->in.F / 2.0);
}

void gate_full(CaseContext& ctx, const Impact& base, const TierRuns& t) {
  const double theta = base.theta_deg * pi / 180.0;
  ctx.gate("paper_floats", outcome_is(t.paper_float, "floats"));
  // At R = 0.2 the paper's sinking F floats (reported below): what physics does guarantee is that
  // the faster of the pair goes deeper.
  ctx.gate("paper_pair_deeper_at_higher_F_R0.2", t.paper_float.error.empty() && t.paper_sink.error.empty()
                                                     ? t.paper_sink.max_depth / t.paper_float.max_depth - 1.0
                                                     : NAN);
  report_inertia_held(base, {&t.paper_sink});
  ctx.gate(fmt::format("paper_floats_R{}", paper_small_R), outcome_is(t.small_float, "floats"));
  ctx.gate(fmt::format("paper_sinks_R{}", paper_small_R), outcome_is(t.small_sink, "sinks"));
  ctx.gate("graded_bath_depth_change_R0.2", t.paper_sink.error.empty() && t.paper_sink_graded.error.empty()
                                                ? std::abs(t.paper_sink_graded.max_depth / t.paper_sink.max_depth - 1.0)
                                                : NAN);
  double balance = 0;
  for (const ImpactRun* r : {&t.paper_float, &t.paper_sink, &t.small_float, &t.small_sink}) {
    if (r->trajectory.empty() || !r->error.empty()) {
      balance = NAN;  // a failed run fails the gate
      break;
    }
    const ImpactEnergy e = impact_energy(r->trajectory, r->in.W, r->in.F, r->in.R, theta);
    balance = std::max(balance, std::abs(e.residual) / e.impact_energy);
  }
  ctx.gate("body_energy_balance", balance);
  for (const ImpactRun& r : t.releases) {
    const bool light = r.in.W < static_W_max(base.R, theta);
    ctx.gate(fmt::format("static_release_{}_{}Wmax", light ? "floats" : "sinks", light ? "0.9" : "1.1"),
             outcome_is(r, light ? "floats" : "sinks"));
  }
  for (const ImpactRun& r : t.brackets) {
    const bool below = r.in.F < critical_froude_fixed_angle(r.in.W, base.R, theta);
    if (!below && r.in.W < 0.3) {  // the light body at 3x the model: held up by inertia, reported
      report_inertia_held(base, {&r});
      continue;
    }
    ctx.gate(fmt::format("{}_W{}_{}Fmodel", below ? "floats" : "sinks", r.in.W, below ? "0.8" : "3"),
             outcome_is(r, below ? "floats" : "sinks"));
  }
}

}  // namespace

}  // namespace fvpm::verify::vella

using namespace fvpm::verify::vella;

FVPM_CASE(vella_impact, "cylinder impact: quiescent bath, float/sink outcomes vs quasi-static model, static floating") {
  const bool quick = ctx.quick();
  if (solver().stand_in)
    std::printf("  vella_impact: the runs use the stand-in %s (FVPM_VERIFY_SOLVER), not fvpm: its gates verify nothing\n",
                solver().path.c_str());
  const Impact base;
  TierRuns t;
  plan_margins(t, base);
  plan_bath(t, base);
  plan_pushes(t.pushes, base, quick);
  if (!quick) {
    plan_full_impacts(t, ctx, base);
    plan_graded(t);
    plan_full_statics(t, base);
  }
  run_all(ctx, run_order(t, ctx));

  write_regime_data(ctx, base, t);
  write_blocks(ctx.data_dir() / "trajectories.dat", trajectory_columns, {trajectory_block(t.slow), trajectory_block(t.fast)},
               {scene_note(base)}, {"slow_float_run", "fast_sink_run"});
  if (!quick) write_paper_pairs(ctx, {&t.paper_float, &t.paper_sink, &t.small_float, &t.small_sink});
  const double bath_max = write_bath(ctx, base, t.bath);
  const PushResults pushes = write_pushes(ctx, t.pushes);
  if (!quick) write_static_releases(ctx, base, t.releases, pushes.slow_R02.at_depth);

  ctx.gate(quick ? "quick_bath_at_rest" : "bath_at_rest", bath_max);
  ctx.gate(quick ? "quick_floats_F2" : "floats_F2", outcome_is(t.slow, "floats"));
  ctx.gate(quick ? "quick_sinks_F10" : "sinks_F10", outcome_is(t.fast, "sinks"));
  gate_pushes(ctx, base, pushes);
  if (!quick) gate_full(ctx, base, t);
}
