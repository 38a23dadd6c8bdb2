// The regime study: the float/sink boundary of the cylinder impact of the vella_impact case (paper
// section IV.D, Fig. 16; Vella & Metcalfe 2007) mapped by bisection. The critical Froude number at
// four weights (R = 0.03) and at R = 0.2 and 0.05, the bath-size check, the paper's pair and the
// band run at 2r/dx = 16, and the paper's sinking run against resolution and radius; their tables
// and gates. It runs in the regime tier only (`make regime`). The scenes are the case's
// (verification/cases/vella_impact/vella_impact.hpp, harness/impact_scene.hpp); every run is an
// `fvpm run` process through the executor (harness/impact_run.hpp), in <out>/regime/runs/. Gates:
// studies/regime/gates.toml; findings: studies/regime/README.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "cases/vella_impact/vella_impact.hpp"
#include "harness/bisection.hpp"
#include "harness/case.hpp"
#include "harness/impact_energy.hpp"
#include "harness/impact_run.hpp"
#include "harness/impact_scene.hpp"
#include "harness/table.hpp"
#include "harness/vella_model.hpp"

using namespace fvpm;
using namespace fvpm::verify;
using namespace fvpm::verify::vella;

namespace {

// The bath-size checks at the slow boundaries (R = 0.03; W = 0.6 and 1, decided at t = 0.9-1.1 and
// 1.3-1.8 sqrt(l_c/g), the impacts that last longest against the bath's walls and floor) are
// one-sided: the enlarged bath must not lower F_c (check_enlarged_bath).
constexpr double bath_check_W[] = {0.6, 1.0};
constexpr double small_R_radius = 0.05, small_R_W = 0.36;  // the small-R bisection
// The 2r/dx = 16 probe between the paper's pair, at this multiple of the model's F_c (3.2823, just
// below the 2r/dx = 8 bracket [3.2827, 3.3123]): with the sinking run (3.342) it brackets F_c at
// 2r/dx = 16 in one run where a bisection would take four (4.2-4.4 h each).
constexpr double res16_probe_over_model = 1.15;

// The study's runs besides the bisections. The diagram's runs (vella_impact.hpp: the margins, the
// model pairs, the paper's pair at R = 0.2 and 0.03) are the vella_impact full tier's scenes and
// tags, made again here so the study's folder holds every run its pages draw. Held in place while
// they run (the run list points into it).
struct StudyRuns : DiagramRuns {
  ImpactRun fine_float, fine_sink, fine_band;  // the paper's pair and the band run at 2r/dx = 16
  std::vector<ImpactRun> study;                // the paper's sinking run against resolution and radius
};

// A bisection's runs as the study keeps them (tables, report pages); the bracketing itself is
// harness/bisection.hpp.
struct Bisection : Bracket {
  std::string tag;  // its runs are tagged TAG_F<F> (reference/vella_impact_regime.csv)
  std::vector<ImpactRun> runs;
  Rows progress;  // {wall seconds so far, lo, hi}: the bracket against its cost (page bisection_cost)
  double wall = 0;
};

std::vector<Bracket> brackets(const std::vector<Bisection>& bs) { return {bs.begin(), bs.end()}; }

// A bath-size check: the enlarged bath's runs and bracket, open above when the body floats at the
// base bracket's upper end, and the base-bath bisection it is made against.
struct BathCheck {
  Bisection enlarged;
  const Bisection* base = nullptr;  // once both have run
};

// The boundaries the study bisects.
struct Boundaries {
  std::vector<Bisection> at_R003;  // the regime boundary at R = 0.03, one per regime_start weight
  Bisection at_R02;                // R = 0.2, W = 0.36
  std::vector<BathCheck> bath;     // one per bath_check_W
  Bisection small_R;               // W = 0.36 at R = 0.05
  // W = 0.36 at the three radii: the excess over the model against R.
  std::vector<std::pair<const Bisection*, double>> excess_chain(const Impact& base) const;
};

// Critical F by bisection (harness/bisection.hpp): the bracket's ends are run first (lo must float,
// hi sink; an end on the wrong side becomes the other end, and the moved end goes 1.5x outward, hi
// at most to F_max), then two runs per round at the bracket's thirds, until the bracket is narrower
// than `width` (2%) of its mid-point. The runs of a round are separate `fvpm run` processes, side
// by side. F_max = 12 keeps a run at R = 0.2 under ~7 min (c0 = 12 F sets the time step).
constexpr double F_max = 12.0;
// The regime boundary's weights and baths. A bisection starts from its stored bracket
// (stored_bracket); without one, from these brackets by measurement
// (reference/vella_impact_regime_runs.csv), as multiples of the model's F_c at R = 0.03: at W = 0.2, 1.05 x floats and 1.15 x sinks; at W = 0.6, 1.15 x and 1.3 x; at W = 1.0,
// 1.4 x and 2 x. W = 0.36 then starts from the paper's pair at R = 0.03 (3.075, 3.342 = 1.077,
// 1.171 x). bisect() moves an end that is on the wrong side.
struct RegimeStart {
  double W, lo, hi;
  double width = 4.0, depth = 2.5;  // the bath [l_c]
};
constexpr RegimeStart regime_start[] = {{0.2, 1.05, 1.15}, {0.36, 1.0, 1.3}, {0.6, 1.15, 1.3}, {1.0, 1.4, 2.0}};

// A bisection's first bracket: the stored one of its tag (reference/vella_impact_regime.csv), else
// [lo, hi]. Outcomes are monotone in F, so the stored bracket's two ends confirm it in two runs,
// where a bisection from a bracket around the model takes 6-10; an end that no longer holds moves
// (bisect()) and the bisection goes on from there, so a changed boundary is still found, and
// Fc_vs_reference measures how far it moved.
std::optional<std::pair<double, double>> stored_bracket(const CaseContext& ctx, const std::string& tag) {
  for (const Record& r : read_csv_records(ctx.reference_dir() / "vella_impact_regime.csv"))
    if (r.at("bisection") == tag) return std::pair{std::stod(r.at("lo")), std::stod(r.at("hi"))};
  return std::nullopt;
}
Trial as_trial(const ImpactRun& r) { return {r.in.F, r.error.empty() ? r.outcome : "error", r.wall_seconds}; }
// `ends`: runs already made at lo and hi (the paper's pair); when no bracket is stored and they
// bracket F_c, the bisection starts from them and does not run its ends again.
BisectOptions regime_bisect_options() {
  BisectOptions opt;
  opt.width = 0.02;
  opt.F_max = F_max;
  return opt;
}
Bisection bisect(CaseContext& ctx, const Impact& base, double lo, double hi, const std::string& tag,
                 const BisectOptions& opt = regime_bisect_options(),
                 std::pair<const ImpactRun*, const ImpactRun*> ends = {}) {
  Bisection b;
  b.tag = tag;
  b.W = base.W;
  b.bath_width = base.width;
  b.bath_depth = base.depth;
  std::vector<Trial> given;
  if (const auto stored = stored_bracket(ctx, tag))
    std::tie(lo, hi) = *stored;
  else if (ends.first && ends.second)
    given = {as_trial(*ends.first), as_trial(*ends.second)};
  if (ends_bracket(given)) b.runs = {*ends.first, *ends.second};
  const RunTrials run = [&](const std::vector<double>& F) {
    std::vector<ImpactRun> batch;
    for (double f : F) batch.push_back(make_run(base, f, tag));
    std::vector<ImpactRun*> jobs;
    for (ImpactRun& r : batch) jobs.push_back(&r);
    run_all(ctx, jobs);
    std::vector<Trial> out;
    for (const ImpactRun& r : batch) {
      out.push_back(as_trial(r));
      b.runs.push_back(r);
    }
    return out;
  };
  const BisectResult res = bisect_critical(run, lo, hi, opt, given);
  b.lo = res.lo;
  b.hi = res.hi;
  b.progress = res.progress;
  b.wall = res.wall;
  return b;
}

// The paper's sinking run (W = 0.36, F = 3.342) at other resolutions and radii, one run each; the
// deepest centre depth is the measure. Against 2r/dx at R = 0.2 it gives the discretisation error
// of the outcome; against R (same W, F, Re, theta) the hydrodynamic part of the resistance, which
// the quasi-static model leaves out: the slamming force ~ pi rho U^2 r is pi R F^2 in units of
// sigma, against at most 2 sigma of capillary pull, and it vanishes only as R -> 0
// (verification/cases/vella_impact/README.md "Why the boundary lies above the model"). R = 0.2 at
// 2r/dx = 8 is the paper_sink run. R = 0.05 at 2r/dx = 8 runs on a graded bath (3 levels beyond
// 3 r: 4,175 particles, ~10 min, against 32,000 uniform): the same resolution as R = 0.2 and 0.1,
// so the depth chain compares radii only.
struct StudyPoint {
  double R;
  int two_r_over_dx;
  int coarsen_levels = 0;
};
constexpr StudyPoint radius_study[] = {{0.05, 8, 3}, {0.2, 16}, {0.1, 8}, {0.1, 4}, {0.2, 4}};  // longest first

// The quasi-static model's F_c at the base's W and contact angle, at the paper's small radius.
double model_Fc_small_R(const Impact& base) {
  return critical_froude_fixed_angle(base.W, paper_small_R, base.theta_deg * pi / 180.0);
}

// The bath-size check: the body at R = 0.03 and W in a 1.5x wider, 1.4x deeper bath, at the base
// bracket's upper end and, if it sinks there, at its lower end. F_c rises with the bath at W = 0.6
// and 1: at W = 1 past 2% from the 4 x 2.5 bath to the 6 x 3.5 one and again to 9 x 4.9 (the stored
// runs; studies/regime/README.md "Bath size"), so no bath a tier can afford holds it within 2% of
// the unbounded one. What the gates need is its direction: a bath that does not lower F_c makes the
// base bath's F_c >= 0.98 x model a lower bound for every larger bath.
void check_enlarged_bath(CaseContext& ctx, const Impact& small_R, BathCheck& out, const Bisection& base_bath) {
  if (!std::isfinite(base_bath.lo) || !std::isfinite(base_bath.hi)) return;
  Impact big = small_R;
  big.width = 1.5 * small_R.width;
  big.depth = 1.4 * small_R.depth;
  Bisection& e = out.enlarged;
  e.tag = fmt::format("bath_x1.5_R{}_W{}", small_R.R, small_R.W);
  e.W = small_R.W;
  e.bath_width = big.width;
  e.bath_depth = big.depth;
  e.lo = -INFINITY;
  e.hi = INFINITY;
  for (double F : {base_bath.hi, base_bath.lo}) {
    ImpactRun r = make_run(big, F, e.tag);
    run_all(ctx, {&r});
    e.runs.push_back(r);
    e.wall += r.wall_seconds;
    if (!r.error.empty() || (r.outcome != "floats" && r.outcome != "sinks")) {
      e.lo = e.hi = NAN;
      break;
    }
    (r.outcome == "floats" ? e.lo : e.hi) = F;
    if (r.outcome == "floats") break;
  }
  out.base = &base_bath;
}

// How far F_c can have fallen from the base bath to the enlarged one, relative to the base: F_c is
// at most the base bracket's upper end there and at least the enlarged bracket's lower end, so the
// fall is at most 1 - lo_big / hi (0 when the enlarged bath floats at the base's upper end; +inf
// when it sinks at both ends). NaN without both brackets.
double bath_fall(const BathCheck& c) {
  if (!c.base || !std::isfinite(c.base->hi) || std::isnan(c.enlarged.lo)) return NAN;
  return 1.0 - c.enlarged.lo / c.base->hi;
}

// The paper's sinking run of the study's radius and resolution (R = 0.2, 2r/dx = 8: paper_sink),
// or none.
const ImpactRun* study_run(const StudyRuns& t, const Impact& base, double R, int res) {
  if (R == base.R && res == base.two_r_over_dx) return &t.paper_sink;
  for (const ImpactRun& r : t.study)
    if (r.in.R == R && r.in.two_r_over_dx == res) return &r;
  return nullptr;
}

// How far F_c can have moved from 2r/dx = 8 to 16 at W = 0.36: the 2r/dx = 16 bracket is the
// largest floating and the smallest sinking F of its three runs; the value is the largest
// |F_16 / F_8 - 1| over both brackets' ends. NaN when either bracket is not a clean one.
double resolution_change(const StudyRuns& t, const Bisection& at_8) {
  double lo = -INFINITY, hi = INFINITY;
  for (const ImpactRun* r : {&t.fine_float, &t.fine_band, &t.fine_sink}) {
    if (r->outcome == "floats") lo = std::max(lo, r->in.F);
    if (r->outcome == "sinks") hi = std::min(hi, r->in.F);
  }
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi) || !std::isfinite(at_8.lo) || !std::isfinite(at_8.hi))
    return NAN;
  return boundary_move(at_8.lo, at_8.hi, lo, hi).at_most;
}

void gate_resolution_at_res16(CaseContext& ctx, const Impact& base, const StudyRuns& t, const Boundaries& bounds) {
  const Bisection* at_8 = nullptr;
  for (const Bisection& b : bounds.at_R003)
    if (b.W == base.W) at_8 = &b;
  std::printf("  regime: 2r/dx = 16, W = %g: F = %.4f %s, F = %.4f %s, F = %.4f %s\n", base.W, t.fine_float.in.F,
              t.fine_float.outcome.c_str(), t.fine_band.in.F, t.fine_band.outcome.c_str(), t.fine_sink.in.F,
              t.fine_sink.outcome.c_str());
  ctx.gate(fmt::format("Fc_resolution_change_R{}_W{}", paper_small_R, base.W), at_8 ? resolution_change(t, *at_8) : NAN);
}

// The diagram's runs (vella_impact.hpp), then the R = 0.03 pair at the paper's resolution,
// 2r/dx = 16, on a bath graded one level more (5 beyond 3 r: the coarsest spacing stays 0.12 l_c;
// 25,670 particles, 77,000-93,000 steps, the longest runs of the study), and the paper's sinking
// run at other resolutions and radii.
void plan_study(StudyRuns& t, const CaseContext& ctx, const Impact& base) {
  plan_margins(t, base);
  plan_full_impacts(t, ctx, base);
  for (ImpactRun* r : {&t.fine_float, &t.fine_sink}) {
    r->in = small_R_impact(base, base.W);
    r->in.two_r_over_dx = 2 * base.two_r_over_dx;
    r->in.coarsen_levels = paper_small_R_levels + 1;
  }
  t.fine_float.in.F = t.paper_float.in.F;
  t.fine_sink.in.F = t.paper_sink.in.F;
  t.fine_float.tag = fmt::format("paper_float_R{}_res{}", paper_small_R, t.fine_float.in.two_r_over_dx);
  t.fine_sink.tag = fmt::format("paper_sink_R{}_res{}", paper_small_R, t.fine_sink.in.two_r_over_dx);
  // The model band's upper edge at the same resolution: with the floating paper run (3.075, above
  // the band's lower edge 0.85 x 2.854) it decides whether F_c at 2r/dx = 16 lies in the band, in
  // one run where a bisection would take four (4.2-4.4 h each; studies/regime/README.md "The band
  // at 2r/dx = 16").
  const double Fm = model_Fc_small_R(base);
  t.fine_band = make_run(t.fine_float.in, res16_probe_over_model * Fm,
                         fmt::format("band_R{}_res{}", paper_small_R, t.fine_float.in.two_r_over_dx));
  for (const StudyPoint& p : radius_study) {
    Impact in = base;
    in.R = p.R;
    in.two_r_over_dx = p.two_r_over_dx;
    in.coarsen_levels = p.coarsen_levels;
    t.study.push_back(make_run(in, ctx.reference_value("paper_F_sink"), fmt::format("study_R{}_res{}", p.R, p.two_r_over_dx)));
  }
}

// The runs no bisection needs, longest first, so the solver processes finish together: the
// 2r/dx = 16 pair and band run, the margins, the model pairs, the paper's pair at R = 0.2; the
// radius study last. The R = 0.03 pair starts its weight's bisection, which runs it.
std::vector<ImpactRun*> beside_bisections(StudyRuns& t) {
  std::vector<ImpactRun*> runs{&t.fine_float, &t.fine_sink, &t.fine_band, &t.slow, &t.fast};
  for (auto& r : t.brackets) runs.push_back(&r);
  runs.insert(runs.end(), {&t.paper_float, &t.paper_sink});
  for (auto& r : t.study) runs.push_back(&r);
  return runs;
}

// Every bisection side by side, each starting as soon as its own inputs exist (no barrier),
// sharing the executor's places with the runs that need no bisection; each one's runs, and so its
// bracket, are the same as when run alone.
// - The regime boundary: F_c at four weights, at R = 0.03 on the graded bath of the paper's pair
//   there. There the liquid's inertia, which the quasi-static model leaves out, is small
//   (slamming / largest capillary pull ~ pi R F^2 / 2 ~ 0.5 at W = 0.36; studies/regime/README.md
//   "Small R"). W = 0.36 starts from that pair (it runs them first), the other weights from
//   regime_start.
// - R = 0.2: F_c at W = 0.36 (the excess over the model against R) and W = 0.6 (the bath-size
//   check), from the bracket [0.8, 3] x F_c(model): at this R the FVPM boundary lies 2.5x above the
//   model (verification/cases/vella_impact/README.md "Why the boundary lies above the model").
// - F_c at W = 0.36 once more at R = 0.05 on a graded bath (2r/dx = 8, 3 levels beyond 3 r; 4,175
//   particles, ~10 min a run): the test of the slamming explanation. The excess of F_c over the
//   quasi-static model for the same R must fall with R, from 0.2 to 0.05 to 0.03. The bracket starts
//   at [1.1, 1.3] x the model; bisect() moves an end that is on the wrong side.
// `beside`: the runs that no bisection needs, longest first, run in the same pool.
void bisect_boundaries(CaseContext& ctx, const Impact& base, StudyRuns& t, Boundaries& out,
                       const std::vector<ImpactRun*>& beside) {
  const double theta = base.theta_deg * pi / 180.0;
  std::vector<std::function<void()>> bisections;
  bisections.push_back([&ctx, &beside] { run_all(ctx, beside); });
  out.at_R003.resize(std::size(regime_start));
  out.bath.resize(std::size(bath_check_W));
  for (std::size_t k = 0; k < out.at_R003.size(); ++k)
    bisections.push_back([&, k] {
      const RegimeStart& p = regime_start[k];
      Impact in = small_R_impact(base, p.W);
      in.width = p.width;
      in.depth = p.depth;
      const double Fm = critical_froude_fixed_angle(p.W, in.R, theta);
      std::pair<const ImpactRun*, const ImpactRun*> ends{};
      if (p.W == t.small_float.in.W) {
        run_all(ctx, {&t.small_float, &t.small_sink});
        ends = {&t.small_float, &t.small_sink};
      }
      out.at_R003[k] = bisect(ctx, in, p.lo * Fm, p.hi * Fm, fmt::format("bisect_R{}_W{}", in.R, p.W), regime_bisect_options(), ends);
      for (std::size_t j = 0; j < out.bath.size(); ++j)
        if (p.W == bath_check_W[j]) check_enlarged_bath(ctx, in, out.bath[j], out.at_R003[k]);
    });
  bisections.push_back([&] {
    Impact in = base;
    in.W = small_R_W;
    const double Fm = critical_froude_fixed_angle(in.W, in.R, theta);
    out.at_R02 = bisect(ctx, in, 0.8 * Fm, 3.0 * Fm, fmt::format("bisect_W{}", in.W));
  });
  bisections.push_back([&] {
    Impact in = base;
    in.R = small_R_radius;
    in.coarsen_levels = 3;
    const double Fm = critical_froude_fixed_angle(in.W, in.R, theta);
    out.small_R = bisect(ctx, in, 1.1 * Fm, 1.3 * Fm, fmt::format("bisect_R{}_W{}", in.R, in.W));
  });
  std::vector<std::thread> threads;
  for (const auto& task : bisections) threads.emplace_back(task);
  for (auto& th : threads) th.join();
}

std::vector<std::pair<const Bisection*, double>> Boundaries::excess_chain(const Impact& base) const {
  const Bisection* at_003 = nullptr;
  for (const Bisection& b : at_R003)
    if (b.W == small_R_W) at_003 = &b;
  return {{&at_R02, base.R}, {&small_R, small_R_radius}, {at_003, paper_small_R}};
}

// ---- tables for studies/regime/figures.gp ----

// The bath-size checks (pages bath_size_W*): per weight, the base bracket and the enlarged bath's,
// open above when the body floats at the base's upper end (bath_size.dat), and every run at R = 0.03
// and that weight with its bath, this tier's and the stored ones (bath_runs.dat, from
// reference/vella_impact_regime_runs.csv).
void write_bath_tables(CaseContext& ctx, const StudyRuns& t, const std::vector<BathCheck>& checks) {
  auto particles = [](const Bisection& b) { return b.runs.empty() ? NAN : double(b.runs.front().particles); };
  Rows brackets, runs;
  std::string note = scene_note(t.small_float.in);
  for (const BathCheck& c : checks) {
    if (!c.base) continue;
    const Bisection &base = *c.base, &big = c.enlarged;
    if (!base.runs.empty()) note = scene_note(base.runs.front().in);
    brackets.push_back({base.W, base.bath_width, base.bath_depth, base.lo, base.hi, base.Fc(), particles(base)});
    brackets.push_back({big.W, big.bath_width, big.bath_depth, big.lo, big.hi, NAN, particles(big)});
    for (const Bisection* b : {&base, &big})
      for (const ImpactRun& r : b->runs)
        runs.push_back({b->W, b->bath_width, b->bath_depth, r.in.F, outcome_is(r, "floats"), outcome_is(r, "sinks"), r.t_decided, 0});
  }
  for (const Record& r : read_csv_records(ctx.reference_dir() / "vella_impact_regime_runs.csv")) {
    const double W = std::stod(r.at("W"));
    const bool checked = std::find(std::begin(bath_check_W), std::end(bath_check_W), W) != std::end(bath_check_W);
    if (r.at("R") != "0.03" || !checked || r.at("two_r_over_dx") != "8") continue;
    runs.push_back({W, std::stod(r.at("bath_width")), std::stod(r.at("bath_depth")), std::stod(r.at("F")),
                    double(r.at("outcome") == "floats"), double(r.at("outcome") == "sinks"), std::stod(r.at("t_decided")), 1});
  }
  note = "symmetry line (particles of the modelled half); " + note;
  write_table(ctx.data_dir() / "bath_size.dat", {"W", "width", "depth", "lo", "hi", "Fc", "particles"}, brackets,
              {note, "per weight: the base bracket, then the enlarged bath's, whose Fc is not given (open above when the body floats at the base's hi)"});
  write_table(ctx.data_dir() / "bath_runs.dat", {"W", "width", "depth", "F", "floats", "sinks", "t_decided", "stored"}, runs,
              {note, "stored = 1: a run of reference/vella_impact_regime_runs.csv; 0: this tier's"});
}

// The regime diagrams at R = 0.2 and 0.03 (every run, the bisected brackets, the models), the
// bisections' cost and the bath-size check.
void write_diagrams(CaseContext& ctx, const Impact& base, const StudyRuns& t, const Boundaries& bounds) {
  std::vector<const ImpactRun*> all{&t.slow, &t.fast, &t.paper_float, &t.paper_sink};
  for (auto& r : t.brackets) all.push_back(&r);
  for (auto& r : bounds.at_R02.runs) all.push_back(&r);
  write_regime_tables(ctx, "", base, all, {bounds.at_R02});
  std::vector<const ImpactRun*> all_small{&t.small_float, &t.small_sink};
  for (auto& b : bounds.at_R003)
    for (auto& r : b.runs)
      if (r.tag != t.small_float.tag && r.tag != t.small_sink.tag) all_small.push_back(&r);
  write_regime_tables(ctx, fmt::format("_R{}", paper_small_R), t.small_float.in, all_small, brackets(bounds.at_R003));
  write_model_table(ctx, base);
  // Bracket of F_c against the wall time spent on it (page bisection_cost).
  std::vector<Rows> blocks;
  std::vector<std::string> names;
  for (const Bisection& b : bounds.at_R003) {
    blocks.push_back(b.progress.empty() ? Rows{{NAN, NAN, NAN}} : b.progress);
    names.push_back(fmt::format("bisection_W{}", b.W));
  }
  write_blocks(ctx.data_dir() / "bisection.dat", {"wall_s_cumulative", "lo", "hi"}, blocks,
               {fmt::format("R = {}: one row per round of runs that narrowed the bracket [lo, hi] of F_c; a round "
                            "costs its longest run (a stored bracket that holds: one round, its two ends)",
                            paper_small_R)},
               names);
  write_bath_tables(ctx, t, bounds.bath);
}

// The R = 0.03 pair at 2r/dx = 8 and 16, and the band run: pair_resolution.dat.
void write_pair_resolution(CaseContext& ctx, const std::vector<const ImpactRun*>& runs) {
  Rows table;
  for (const ImpactRun* r : runs) {
    table.push_back({double(r->in.two_r_over_dx), r->in.F, outcome_is(*r, "floats"), outcome_is(*r, "sinks"), r->max_depth,
                     depth_fraction(*r), r->t_decided, double(r->particles), double(r->steps), r->wall_seconds,
                     double(r->in.coarsen_levels)});
    std::printf("  regime: R = %g, F = %g, 2r/dx = %d: %s, deepest centre %.4f l_c, decided at t = %.4f (%ld steps, %.0f s)\n",
                r->in.R, r->in.F, r->in.two_r_over_dx, r->outcome.c_str(), r->max_depth, r->t_decided, r->steps, r->wall_seconds);
  }
  write_table(ctx.data_dir() / "pair_resolution.dat",
              {"two_r_over_dx", "F", "floats", "sinks", "max_depth", "depth_fraction", "t_decided", "particles", "steps",
               "wall_s", "coarsen_levels"},
              table, {scene_note(runs.front()->in) + "; 2r/dx = 16 graded one level more"});
}

// F_c over the model against R at W = 0.36 (page small_R).
void write_small_R(CaseContext& ctx, const Impact& base, const Boundaries& bounds) {
  const double theta = base.theta_deg * pi / 180.0;
  Rows rows;
  for (const auto& [b, R] : bounds.excess_chain(base)) {
    if (!b) continue;
    const double Fm = critical_froude_fixed_angle(b->W, R, theta);
    rows.push_back({R, b->W, b->lo, b->hi, b->Fc(), Fm, b->Fc() / Fm - 1.0,
                    b->runs.empty() ? NAN : double(b->runs.front().particles), b->wall});
    std::printf("  regime: W = %g, R = %g: bisected F_c in [%.4f, %.4f]; model %.4f\n", b->W, R, b->lo, b->hi, Fm);
  }
  write_table(ctx.data_dir() / "small_R.dat",
              {"R", "W", "lo", "hi", "Fc", "Fc_model", "excess", "particles", "wall_s"}, rows,
              {fmt::format("W = {}, theta = {} deg, Re = {} at F = {}, 2r/dx = {}, bath {} x {} l_c; R = {} and {} on graded baths",
                           small_R_W, base.theta_deg, base.Re, base.F_ref, base.two_r_over_dx, base.width, base.depth,
                           small_R_radius, paper_small_R)});
}

// The paper's sinking run against resolution and radius (page radius_study).
void write_radius_study(CaseContext& ctx, const Impact& base, const StudyRuns& t) {
  Rows rows;
  std::vector<Rows> blocks;
  std::vector<std::string> names;
  std::vector<const ImpactRun*> points{&t.paper_sink};
  for (const ImpactRun& r : t.study) points.push_back(&r);
  for (const ImpactRun* r : points) {
    rows.push_back({r->in.R, double(r->in.two_r_over_dx), 2.0 * r->in.R / r->in.two_r_over_dx, r->max_depth,
                    sink_centre_depth(r->in), depth_fraction(*r), outcome_is(*r, "floats"), outcome_is(*r, "sinks"),
                    double(r->particles), double(r->steps), r->wall_seconds, double(r->in.coarsen_levels)});
    blocks.push_back(trajectory_block(*r));
    names.push_back(fmt::format("R{}_res{}", r->in.R, r->in.two_r_over_dx));
    std::printf("  regime: W = %g, F = %g, R = %g, 2r/dx = %d: deepest centre %.4f l_c = %.3f of the sink depth (%s)\n",
                r->in.W, r->in.F, r->in.R, r->in.two_r_over_dx, r->max_depth, depth_fraction(*r), r->outcome.c_str());
  }
  const std::string note = fmt::format("W = {}, F = {}, theta = {} deg, Re = {} at F = {}, bath {} x {} l_c, symmetry line",
                                       base.W, t.paper_sink.in.F, base.theta_deg, base.Re, base.F_ref, base.width, base.depth);
  write_table(ctx.data_dir() / "radius_study.dat",
              {"R", "two_r_over_dx", "dx", "max_depth", "sink_centre_depth", "depth_fraction", "floats", "sinks", "particles",
               "steps", "wall_s", "coarsen_levels"},
              rows, {note});
  write_blocks(ctx.data_dir() / "radius_trajectories.dat", trajectory_columns, blocks, {note}, names);
}

void print_boundaries(const Impact& base, const Boundaries& bounds) {
  const double theta = base.theta_deg * pi / 180.0;
  std::vector<std::pair<const Bisection*, double>> all{{&bounds.at_R02, base.R}};
  for (const Bisection& b : bounds.at_R003) all.push_back({&b, paper_small_R});
  for (const auto& [bp, R] : all) {
    const Bisection& b = *bp;
    const double Fm = critical_froude_fixed_angle(b.W, R, theta);
    std::printf("  regime: W = %g: bisected F_c in [%.4f, %.4f]; model (R = %g, theta = %g) %.4f, point load %.4f; "
                "barrier beyond the model's W (F_c^2 - F_model^2) / 2 in [%.3f, %.3f] sigma l_c\n",
                b.W, b.lo, b.hi, R, base.theta_deg, Fm, critical_froude_point_load(b.W), 0.5 * b.W * (b.lo * b.lo - Fm * Fm),
                0.5 * b.W * (b.hi * b.hi - Fm * Fm));
  }
  for (const BathCheck& c : bounds.bath)
    if (c.base)
      std::printf("  regime: R = %g: bath %g x %g l_c: F_c(W = %g) in [%.4f, %.4f]; %g x %g: [%.4f, %.4f]\n", paper_small_R,
                  c.base->bath_width, c.base->bath_depth, c.base->W, c.base->lo, c.base->hi, c.enlarged.bath_width,
                  c.enlarged.bath_depth, c.enlarged.lo, c.enlarged.hi);
}

// ---- gates (studies/regime/gates.toml) ----

// Every bisection's F_c against the bracket the study measured before (reference/
// vella_impact_regime.csv, with its revision and command): the largest relative change of the
// midpoint. NaN when a bisection found no boundary or has no stored bracket.
double largest_change_from_reference(const CaseContext& ctx, const Boundaries& bounds) {
  std::map<std::string, double> stored;
  for (const Record& r : read_csv_records(ctx.reference_dir() / "vella_impact_regime.csv"))
    stored[r.at("bisection")] = 0.5 * (std::stod(r.at("lo")) + std::stod(r.at("hi")));
  std::vector<const Bisection*> all{&bounds.small_R, &bounds.at_R02};  // the enlarged bath's check is no bisection
  for (const Bisection& b : bounds.at_R003) all.push_back(&b);
  double largest = 0;
  for (const Bisection* b : all) {
    const auto it = stored.find(b->tag);
    const double change = it == stored.end() ? NAN : b->Fc() / it->second - 1.0;
    std::printf("  regime: %s: F_c %.4f, stored %.4f: %+.2f%%\n", b->tag.c_str(), b->Fc(),
                it == stored.end() ? NAN : it->second, 100.0 * change);
    largest = std::isfinite(change) ? std::max(largest, std::abs(change)) : NAN;
    if (std::isnan(largest)) break;
  }
  return largest;
}

void gate_regime(CaseContext& ctx, const Impact& base, const StudyRuns& t, const Boundaries& bounds) {
  const double theta = base.theta_deg * pi / 180.0;
  ctx.gate("Fc_vs_reference", largest_change_from_reference(ctx, bounds));
  ctx.gate(fmt::format("paper_floats_R{}_res{}", paper_small_R, t.fine_float.in.two_r_over_dx), outcome_is(t.fine_float, "floats"));
  ctx.gate(fmt::format("paper_sinks_R{}_res{}", paper_small_R, t.fine_sink.in.two_r_over_dx), outcome_is(t.fine_sink, "sinks"));
  gate_resolution_at_res16(ctx, base, t, bounds);
  int decreasing_violations = 0;
  for (std::size_t k = 0; k < bounds.at_R003.size(); ++k) {
    const Bisection& b = bounds.at_R003[k];
    // One-sided: the quasi-static model leaves out every resistance but the static meniscus.
    ctx.gate(fmt::format("Fc_above_model_R{}_W{}", paper_small_R, b.W),
             b.lo / critical_froude_fixed_angle(b.W, paper_small_R, theta));
    if (k > 0 && !(b.Fc() < bounds.at_R003[k - 1].Fc())) ++decreasing_violations;
  }
  ctx.gate("boundary_decreasing_in_W", decreasing_violations);
  for (std::size_t j = 0; j < bounds.bath.size(); ++j)
    ctx.gate(fmt::format("bath_Fc_fall_R{}_W{}", paper_small_R, bath_check_W[j]), bath_fall(bounds.bath[j]));
  const ImpactRun* fine = study_run(t, base, base.R, 16);
  ctx.gate("sink_run_depth_resolution_R0.2", fine && fine->error.empty() && t.paper_sink.error.empty()
                                                 ? std::abs(fine->max_depth / t.paper_sink.max_depth - 1.0)
                                                 : NAN);
  // Smaller R, same W, F and Re: less hydrodynamic resistance, so the body must get deeper.
  int growth_violations = 0;
  const ImpactRun* chain[] = {study_run(t, base, 0.2, 8), study_run(t, base, 0.1, 8), study_run(t, base, 0.05, 8)};
  for (int k = 0; k < 3; ++k)
    if (!chain[k] || !std::isfinite(depth_fraction(*chain[k])) ||
        (k > 0 && !(depth_fraction(*chain[k]) > depth_fraction(*chain[k - 1]))))
      ++growth_violations;
  ctx.gate("sink_run_depth_grows_as_R_falls", growth_violations);
  // The excess over the model must fall from R = 0.2 to 0.05 to 0.03 (count of violations; a
  // missing bisection counts as one).
  int excess_violations = 0;
  double previous = NAN;
  for (const auto& [b, R] : bounds.excess_chain(base)) {
    const double e = b ? b->Fc() / critical_froude_fixed_angle(b->W, R, theta) - 1.0 : NAN;
    if (!std::isfinite(e) || (std::isfinite(previous) && !(e < previous))) ++excess_violations;
    previous = e;
  }
  ctx.gate("model_excess_falls_with_R", excess_violations);
}

// The CFL number of reference/vella_impact_regime_runs.csv. Each bisection confirms its stored
// bracket by rerunning the two ends, so they must be the stored scenes; the verification cases'
// impacts run vella_impact.toml's CFL (reference/cost.md 9.8).
constexpr double stored_runs_cfl = 0.4;

}  // namespace

FVPM_STUDY(regime, Tier::regime, FVPM_SOURCE_DIR "/studies/regime",
           "cylinder impact's regime diagram: critical Froude number by bisection against the quasi-static model") {
  if (solver().stand_in)
    std::printf("  regime: the runs use the stand-in %s (FVPM_VERIFY_SOLVER), not fvpm: its gates verify nothing\n",
                solver().path.c_str());
  Impact base;
  base.cfl = stored_runs_cfl;
  StudyRuns t;
  plan_study(t, ctx, base);
  Boundaries bounds;
  const std::vector<ImpactRun*> beside = beside_bisections(t);
  bisect_boundaries(ctx, base, t, bounds, beside);

  write_diagrams(ctx, base, t, bounds);
  write_small_R(ctx, base, bounds);
  write_radius_study(ctx, base, t);
  print_boundaries(base, bounds);
  write_pair_resolution(ctx, {&t.small_float, &t.small_sink, &t.fine_float, &t.fine_sink, &t.fine_band});
  gate_regime(ctx, base, t, bounds);
}
