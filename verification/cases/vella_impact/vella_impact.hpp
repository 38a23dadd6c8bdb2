#pragma once
// The vella_impact case's public interface: the runs it makes near the float/sink boundary, how it
// plans and runs them, and the regime-diagram tables it writes, for other code that makes the same
// runs (the same scenes and tags) and draws them. vella_impact.cpp says what the case verifies.
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "harness/case.hpp"
#include "harness/impact_run.hpp"
#include "harness/impact_scene.hpp"
#include "harness/table.hpp"

namespace fvpm::verify::vella {

inline constexpr double pi = std::numbers::pi;

inline constexpr double paper_small_R = 0.03;  // the full tier's second paper pair
inline constexpr int paper_small_R_levels = 4;  // its bath: graded 4 levels beyond 3 r (7,485 particles)

// The runs the regime diagrams draw (runs.dat at R = 0.2, runs_R0.03.dat), by role. Held in place
// while they run (the run list points into them).
struct DiagramRuns {
  ImpactRun slow, fast;                                        // every tier: the margins
  ImpactRun paper_float, paper_sink, small_float, small_sink;  // full tier: the paper's pair at R = 0.2 and 0.03
  std::vector<ImpactRun> brackets;                             // full tier: 0.8x / 3x the model at W = 0.2, 0.6
};

// A bracket of the critical Froude number at weight W: floats at lo, sinks at hi (NaN: none).
struct Bracket {
  double W = 0, lo = NAN, hi = NAN;
  double bath_width = NAN, bath_depth = NAN;  // the bath it was bisected in [l_c]
  double Fc() const { return 0.5 * (lo + hi); }
};

// This build's fvpm, or the stand-in FVPM_VERIFY_SOLVER names (verification/stand_in/).
const SolverProgram& solver();
// Runs them with solver() through the case's executor (harness/impact_run.hpp).
void run_all(CaseContext& ctx, const std::vector<ImpactRun*>& runs);
// The base scene at the paper's small radius, on its graded bath, at weight W.
Impact small_R_impact(const Impact& base, double W);
// The classifier's sink depth (of the body's top below the surface) and of the centre, and a run's
// deepest centre depth as a fraction of the latter.
double sink_contact_depth(const Impact& in);
double sink_centre_depth(const Impact& in);
double depth_fraction(const ImpactRun& r);
// A run's trajectory, or one row of NaN for a run that has none (a table block is never empty).
Rows trajectory_block(const ImpactRun& r);
// One line naming the scene of a radius's runs: the header the report pages read.
std::string scene_note(const Impact& at);

// Every tier: W = 0.36, F = 2 (floats) and F = 10 (sinks) at R = 0.2, tagged margin_F<F>.
void plan_margins(DiagramRuns& t, const Impact& base);
// Full tier: the model pairs (pair_W<W>_F<F>) and the paper's pair at R = 0.2 (paper_float,
// paper_sink) and at R = 0.03 (paper_float_R0.03, paper_sink_R0.03); the paper's F from the
// [reference] table of the gates.toml of `ctx`.
void plan_full_impacts(DiagramRuns& t, const CaseContext& ctx, const Impact& base);
// The regime diagram's tables at one radius: runs<suffix>.dat (every run with its outcome) and
// boundary<suffix>.dat (the brackets with the models' F_c at that R; one NaN row without any).
void write_regime_tables(CaseContext& ctx, const std::string& suffix, const Impact& at,
                         const std::vector<const ImpactRun*>& runs, const std::vector<Bracket>& boundary);
// F_c of the line load coupled to the body (docs/method.md 10.8), sinking at sink_contact_depth:
// informative, not a gate. NaN where it finds none.
double dynamic_line_load_froude(double W, const Impact& at);
// The quasi-static models' F_c against W (model.dat), and in the full tier the informative
// dynamic model's (model_dynamic.dat).
void write_model_table(CaseContext& ctx, const Impact& base);

}  // namespace fvpm::verify::vella
