#pragma once
// What the two files of the vella_impact case share: vella_impact.cpp (every tier's runs, report
// tables and gates) and vella_impact_regime.cpp (the regime tier's: the bisections, the 2r/dx = 16
// pair, the radius study). Internal to the case; vella_impact.cpp says what it verifies.
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "harness/case.hpp"
#include "harness/impact_run.hpp"
#include "harness/impact_scene.hpp"
#include "harness/table.hpp"

namespace fvpm::verify::vella {

inline constexpr double pi = std::numbers::pi;

inline constexpr double bath_check_W = 0.6;  // the cheapest weight (F_c ~ 4, c0 = 12 F) for the bath-size check
inline constexpr double bath_check_width = 0.01;  // its brackets, / F_c: resolves a 2% change of F_c
inline constexpr double small_R_radius = 0.05, small_R_W = 0.36;  // the regime tier's small-R bisection
inline constexpr double weights_R02[] = {small_R_W, bath_check_W};  // the regime tier's bisections at R = 0.2
inline constexpr double paper_small_R = 0.03;  // the full tier's second paper pair and the regime boundary's R
inline constexpr int paper_small_R_levels = 4;  // its bath: graded 4 levels beyond 3 r (7,485 particles)
// The gate whose band (|F_c / F_c(model) - 1| <= threshold) the 2r/dx = 16 edge run tests.
inline constexpr const char* model_band_gate = "Fc_vs_model_R0.03_W0.36";

// Every run a tier makes besides the bisections, by role. Held in place while they run (the run
// list points into it).
struct TierRuns {
  ImpactRun bath, slow, fast;                                                 // every tier
  ImpactRun paper_float, paper_sink, paper_sink_graded, small_float, small_sink, push;  // full tier
  std::vector<ImpactRun> brackets, releases;                                  // full tier
  ImpactRun fine_float, fine_sink, fine_band;                                 // regime tier
  std::vector<ImpactRun> study;                                               // regime tier
};

// A bisection's runs as the case keeps them (regime tables, report pages); the bracketing itself is
// harness/bisection.hpp.
struct Bisection {
  std::string tag;                   // its runs are tagged TAG_F<F> (reference/vella_impact_regime.csv)
  double W = 0, lo = NAN, hi = NAN;  // NaN: no clean boundary (reported, gates fail)
  std::vector<ImpactRun> runs;
  Rows progress;  // {wall seconds so far, lo, hi}: the bracket against its cost (work-precision page)
  double wall = 0;
  double Fc() const { return 0.5 * (lo + hi); }
};

// The boundaries the regime tier bisects; empty outside it.
struct Boundaries {
  std::vector<Bisection> at_R003;  // the regime boundary at R = 0.03, one per regime_start weight
  std::vector<Bisection> at_R02;   // R = 0.2: W = 0.36 and the bath-size check's W = 0.6
  Bisection enlarged;              // W = 0.6 again in the enlarged bath
  const Bisection* bath_base = nullptr;  // its base-bath bisection, once both have run
  Bisection small_R;               // W = 0.36 at R = 0.05
  // W = 0.36 at the three radii: the excess over the model against R.
  std::vector<std::pair<const Bisection*, double>> excess_chain(const Impact& base) const;
};

// ---- vella_impact.cpp ----

// This build's fvpm, or the stand-in FVPM_VERIFY_SOLVER names (verification/stand_in/).
const SolverProgram& solver();
// Runs them with solver() through the case's executor (harness/impact_run.hpp).
void run_all(CaseContext& ctx, const std::vector<ImpactRun*>& runs);
// The base scene at the paper's small radius, on its graded bath, at weight W.
Impact small_R_impact(const Impact& base, double W);
// The classifier's sink depth of the centre, and a run's deepest centre depth as a fraction of it.
double sink_centre_depth(const Impact& in);
double depth_fraction(const ImpactRun& r);
// A run's trajectory, or one row of NaN for a run that has none (a table block is never empty).
Rows trajectory_block(const ImpactRun& r);
// One line naming the scene of a radius's runs: the header the report pages read.
std::string scene_note(const Impact& at);

// ---- vella_impact_regime.cpp ----

// The 2r/dx = 16 pair and band run, and the radius study's runs.
void plan_regime(TierRuns& t, const CaseContext& ctx, const Impact& base);
// Every bisection, side by side, each as soon as its inputs exist; `beside` runs in the same pool.
void bisect_boundaries(CaseContext& ctx, const Impact& base, TierRuns& t, Boundaries& out,
                       const std::vector<ImpactRun*>& beside);
// The regime tier's tables (verification/cases/vella_impact/figures.gp) and log lines.
void write_pair_resolution(CaseContext& ctx, const std::vector<const ImpactRun*>& runs);
void write_small_R(CaseContext& ctx, const Impact& base, const Boundaries& bounds);
void write_radius_study(CaseContext& ctx, const Impact& base, const TierRuns& t);
void print_boundaries(const Impact& base, const Boundaries& bounds);
// The regime tier's gates (verification/cases/vella_impact/gates.toml).
void gate_regime(CaseContext& ctx, const Impact& base, const TierRuns& t, const Boundaries& bounds);

}  // namespace fvpm::verify::vella
