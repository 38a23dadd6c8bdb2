// The vella_impact case's prescribed-speed pushes (push.hpp): plans, the references at each
// speed, the report's tables and the gates. Units as vella_impact.cpp: l_c, sqrt(l_c/g), sigma.
#include "cases/vella_impact/push.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "cases/vella_impact/vella_impact.hpp"
#include "harness/impact_energy.hpp"
#include "harness/line_load.hpp"
#include "harness/table.hpp"
#include "harness/vella_model.hpp"

namespace fvpm::verify::vella {

Rows static_force_curve(double R, double theta, double bath_width) {
  Rows rows;
  for (int k = 0; k <= 200; ++k) {
    const double beta = (pi - theta) + theta * k / 200.0;
    rows.push_back({beta, fixed_angle_centre_depth(beta, R, theta), fixed_angle_force(beta, R, theta),
                    fixed_angle_datum_depth(beta, R, theta, bath_width)});
  }
  return rows;
}

namespace {

// ---- the slow pushes ----

// 0.1 sqrt(g l_c) at both radii: at R = 0.2 the force is then speed-independent from Z_c = 0.2
// (README "Static floating"); at R = 0.03 the linear line-load response (docs/method.md 10.8) puts
// the dynamic excess of this speed at 31% of the static force at Z_c = 0.175, 12% at 0.3 and
// under 4% from 0.5, so the small radius is gated from there.
constexpr double slow_speed = 0.1;            // [sqrt(g l_c)]
constexpr double slow_t_end_R02 = 15.0;       // 1.5 l_c down: past the force maximum and the closing of the menisci
// 1.0 l_c down: past the force maximum (Z_c = 0.95), before the menisci close over the body at
// Z_c ~ 1.05, where the closing jet passes Mach 0.1 at c0 = 12 and the run goes unstable.
constexpr double slow_t_end_small = 10.5;
constexpr double slow_gate_from_R02 = 0.2;    // [l_c]: nearer first touch the force is under half its maximum
constexpr double slow_gate_from_small = 0.5;  // [l_c]: where the slow push is quasi-static at R = 0.03
constexpr double slow_window = 1.0;           // [sqrt(l_c/g)]: the mean that removes the acoustic ringing
// The small radius's pushes on its graded bath at 2r/dx = 4: the U = 1 push's force over the
// gated depths changes by 0.2% from 2r/dx = 8 (README "Pushes at the small radius").
constexpr int small_push_two_r_over_dx = 4;

// ---- the dynamic pushes (the small radius) ----
constexpr double dynamic_push_speeds[] = {0.3, 1.0};  // [sqrt(g l_c)]
// Gated over these centre depths [l_c]: past the entry transient, and before the meniscus slope
// saturates the linear response (P / 2 = 0.4 at Z = 0.2) or waves return from the side walls.
constexpr double dynamic_from = 0.1, dynamic_to = 0.2;

Impact small_push(const Impact& base, double U, double t_end) {
  Impact in = small_R_impact(base, base.W);
  in.two_r_over_dx = small_push_two_r_over_dx;
  in.push_speed = U;
  in.t_end = t_end;
  return in;
}

// Window means of the force (full windows only): rows {t, centre depth, mean force}.
Rows window_mean_force(const Rows& trajectory, double window) {
  std::vector<bool> full;
  const std::vector<double> mean = centred_mean(trajectory, kForce, window, &full);
  Rows out;
  for (std::size_t k = 0; k < trajectory.size(); ++k)
    if (full[k]) out.push_back({trajectory[k][0], trajectory[k][1], mean[k]});
  return out;
}

// The largest |F_mean / F_model - 1| from `from` to the level-rise model's force maximum.
double slow_vs_level_rise(const Rows& mean, const Impact& in, double from) {
  const double theta = in.theta_deg * pi / 180.0;
  double top_depth = NAN, top_force = -1;
  for (const auto& c : static_force_curve(in.R, theta, in.width))
    if (c[2] > top_force) top_force = c[2], top_depth = c[3];
  double worst = NAN;
  for (const auto& row : mean) {
    if (!(row[1] >= from && row[1] <= top_depth)) continue;
    const double dev = std::abs(row[2] / fixed_angle_force_at_depth(row[1], in.R, theta, in.width) - 1.0);
    worst = std::isnan(worst) ? dev : std::max(worst, dev);
  }
  return worst;
}

SlowPush write_slow_push(CaseContext& ctx, const ImpactRun& push, const std::string& suffix, double from) {
  const Impact& in = push.in;
  const double theta = in.theta_deg * pi / 180.0;
  SlowPush out;
  Rows mean = window_mean_force(push.trajectory, slow_window);
  for (const auto& row : mean)
    if (!(row[2] <= out.F_max)) out.F_max = row[2], out.at_depth = row[1];
  if (push.error.empty()) out.vs_level_rise = slow_vs_level_rise(mean, in, from);
  if (mean.empty()) mean.push_back({NAN, NAN, NAN});
  write_blocks(ctx.data_dir() / fmt::format("static_push{}.dat", suffix), trajectory_columns, {trajectory_block(push)},
               {fmt::format("push at {} sqrt(g l_c), mu = {}, bath {} x {} l_c, 2r/dx = {}; smoothed max {:.4f} at "
                            "centre depth {:.4f}; model W_max {:.4f}; gated from Z_c = {}",
                            in.push_speed, impact_scene(in).fluid.mu, in.width, in.depth, in.two_r_over_dx, out.F_max,
                            out.at_depth, static_W_max(in.R, theta), from)},
               {"pushed_run"});
  write_table(ctx.data_dir() / fmt::format("static_push_mean{}.dat", suffix), {"t", "depth", "force_y_mean"}, mean,
              {fmt::format("force averaged over {} sqrt(l_c/g), centred", slow_window)});
  write_table(ctx.data_dir() / fmt::format("static_model{}.dat", suffix),
              {"beta", "centre_depth", "force_y", "centre_depth_level_rise"}, static_force_curve(in.R, theta, in.width),
              {fmt::format("fixed-angle model, R = {}, theta = {} deg: centre depth in an infinite bath, and below the "
                           "initial level of the {} l_c bath whose level rises by F / {}",
                           in.R, in.theta_deg, in.width, in.width)});
  std::printf("  vella_impact: slow push R = %g: largest mean force %.4f sigma at centre depth %.3f; model W_max %.4f; "
              "largest deviation from the level-rise model from Z_c = %g: %.4f\n",
              in.R, out.F_max, out.at_depth, static_W_max(in.R, theta), from, out.vs_level_rise);
  return out;
}

// The line-load force at every row's centre depth, taken as the load point's depth (the point
// load has no size: the ambiguity is O(R), README "Pushes at the small radius").
std::vector<double> line_load_at_rows(const Rows& trajectory, double U) {
  constexpr int steps = 800;
  const double dt = dynamic_to / U / steps;
  const std::vector<double> P = line_load_push(U, dt, steps);
  std::vector<double> F;
  for (const auto& row : trajectory) {
    const double n = row[kDepth] / (U * dt);  // the row's place on the push's intervals
    if (!(n >= 1 && n <= steps)) {
      F.push_back(NAN);
      continue;
    }
    const int j = std::min(int(n), steps - 1);
    F.push_back(saturated_line_force(P[j] + (n - j) * (P[j + 1] - P[j])));
  }
  return F;
}

// The fixed-angle force in an infinite bath at centre depth Z_c; NaN off the meniscus path.
double static_force_at(double Z_c, double R, double theta) {
  try {
    return fixed_angle_force_at_depth(Z_c, R, theta, INFINITY);
  } catch (const std::invalid_argument&) {
    return NAN;
  }
}

// One dynamic push: its block for the report (the trajectory, the line-load force, the static
// force) and the means over the gated depths.
DynamicPush dynamic_push(const ImpactRun& run, Rows& block) {
  const double theta = run.in.theta_deg * pi / 180.0;
  DynamicPush d;
  d.U = run.in.push_speed;
  const std::vector<double> line = line_load_at_rows(run.trajectory, d.U);
  double push = 0, load = 0, stat = 0;
  int n = 0;
  for (std::size_t k = 0; k < run.trajectory.size(); ++k) {
    const auto& row = run.trajectory[k];
    const bool wetted = row[kDepth] > -run.in.R && row[kDepth] < sink_centre_depth(run.in) - run.in.R;
    const double F_static = wetted ? static_force_at(row[kDepth], run.in.R, theta) : NAN;
    block.push_back({row[kTime], row[kDepth], row[kForce], line[k], F_static});
    if (!(row[kDepth] >= dynamic_from && row[kDepth] <= dynamic_to)) continue;
    push += row[kForce], load += line[k], stat += F_static, ++n;
  }
  if (n > 0 && run.error.empty()) d.push = push / n, d.line_load = load / n, d.static_force = stat / n;
  return d;
}

std::vector<DynamicPush> write_dynamic_pushes(CaseContext& ctx, const std::vector<ImpactRun>& runs) {
  std::vector<DynamicPush> out;
  std::vector<Rows> blocks;
  std::vector<std::string> names;
  Rows table;
  for (const ImpactRun& r : runs) {
    Rows block;
    out.push_back(dynamic_push(r, block));
    const DynamicPush& d = out.back();
    table.push_back({d.U, d.push, d.line_load, d.static_force, d.excess(), d.vs_line_load()});
    blocks.push_back(block.empty() ? Rows{std::vector<double>(5, NAN)} : block);
    names.push_back(fmt::format("U{}", d.U));
    std::printf("  vella_impact: push R = %g at U = %g: mean force over Z_c %g-%g %.4f sigma; line load %.4f (%+.4f); "
                "static %.4f, excess %.4f\n",
                r.in.R, d.U, dynamic_from, dynamic_to, d.push, d.line_load, d.vs_line_load(), d.static_force, d.excess());
  }
  const Impact& in = runs.front().in;
  const std::string note = fmt::format("R = {}, mu = {:.6f}, c0 = 12, bath {} x {} l_c graded {} levels, 2r/dx = {}; gated "
                                       "over Z_c = {} to {}",
                                       in.R, impact_scene(in).fluid.mu, in.width, in.depth, in.coarsen_levels,
                                       in.two_r_over_dx, dynamic_from, dynamic_to);
  write_blocks(ctx.data_dir() / fmt::format("dynamic_push_R{}.dat", paper_small_R),
               {"t", "depth", "force_y", "force_line_load", "force_static"}, blocks, {note}, names);
  write_table(ctx.data_dir() / fmt::format("dynamic_push_table_R{}.dat", paper_small_R),
              {"U", "push", "line_load", "static", "excess", "push_over_line_load_minus_1"}, table, {note});
  return out;
}

}  // namespace

namespace {

ImpactRun dynamic_push_run(const Impact& base, double U) {
  ImpactRun r;
  // To one window past the gated depths: the body starts one dx above the surface.
  r.in = small_push(base, U, (dynamic_to + 2.0 * paper_small_R) / U + 0.05);
  r.in.push_at_impact_mu = true;  // the line load is inviscid (mu = 0 moves the U = 1 force by 0.05%)
  r.tag = fmt::format("push_R{}_U{}", paper_small_R, U);
  return r;
}

}  // namespace

void plan_pushes(PushRuns& p, const Impact& base, bool quick) {
  p.quick = quick;
  if (quick) {  // the cheapest push (~30 s): the dynamic check at U = 1
    p.dynamic.push_back(dynamic_push_run(base, dynamic_push_speeds[std::size(dynamic_push_speeds) - 1]));
    return;
  }
  p.slow_R02.in = base;
  p.slow_R02.in.push_speed = slow_speed;
  p.slow_R02.in.t_end = slow_t_end_R02;
  p.slow_R02.tag = "static_push";
  p.slow_small.in = small_push(base, slow_speed, slow_t_end_small);
  p.slow_small.tag = fmt::format("static_push_R{}", paper_small_R);
  for (double U : dynamic_push_speeds) p.dynamic.push_back(dynamic_push_run(base, U));
}

std::vector<ImpactRun*> push_run_list(PushRuns& p) {
  std::vector<ImpactRun*> runs;
  if (!p.quick) runs = {&p.slow_small, &p.slow_R02};
  for (auto& r : p.dynamic) runs.push_back(&r);
  return runs;
}

PushResults write_pushes(CaseContext& ctx, const PushRuns& p) {
  PushResults r;
  if (!p.quick) {
    r.slow_R02 = write_slow_push(ctx, p.slow_R02, "", slow_gate_from_R02);
    r.slow_small = write_slow_push(ctx, p.slow_small, fmt::format("_R{}", paper_small_R), slow_gate_from_small);
  }
  r.dynamic = write_dynamic_pushes(ctx, p.dynamic);
  return r;
}

void gate_pushes(CaseContext& ctx, const Impact& base, const PushResults& r) {
  if (ctx.quick()) {
    ctx.gate(fmt::format("quick_push_U1_vs_line_load_R{}", paper_small_R), std::abs(r.dynamic.back().vs_line_load()));
    return;
  }
  ctx.gate("static_Fmax_vs_Wmax", std::abs(r.slow_R02.F_max / static_W_max(base.R, base.theta_deg * pi / 180.0) - 1.0));
  ctx.gate("static_push_vs_level_rise_R0.2", r.slow_R02.vs_level_rise);
  ctx.gate(fmt::format("static_push_vs_level_rise_R{}", paper_small_R), r.slow_small.vs_level_rise);
  for (const DynamicPush& d : r.dynamic)
    ctx.gate(fmt::format("push_U{}_vs_line_load_R{}", d.U, paper_small_R), std::abs(d.vs_line_load()));
  // The excess over the static meniscus falls with the speed: slower over faster.
  const DynamicPush &slow = r.dynamic.front(), &fast = r.dynamic.back();
  ctx.gate(fmt::format("push_excess_falls_with_U_R{}", paper_small_R), slow.excess() / fast.excess());
}

}  // namespace fvpm::verify::vella
