#pragma once
// The vella_impact case's prescribed-speed pushes (full tier): the body driven down at a constant
// speed, its force against centre depth compared with the limit that holds at that speed.
// - Slow pushes at R = 0.2 and 0.03: the static fixed-angle force with the bath's level rise
//   (docs/method.md 10.4), and the largest force against the largest weight that floats (10.5).
// - Pushes at U = 0.3 and 1 at R = 0.03: the linear capillary-gravity response of a line load
//   (docs/method.md 10.8), and their excess over the static force falling with U.
#include <cmath>
#include <vector>

#include "harness/case.hpp"
#include "harness/impact_run.hpp"
#include "harness/impact_scene.hpp"
#include "harness/table.hpp"

namespace fvpm::verify::vella {

// The pushes, held in place while they run (the run list points into them).
struct PushRuns {
  bool quick = false;                  // the quick tier: the U = 1 push only
  ImpactRun slow_R02, slow_small;      // full tier: slow pushes at R = 0.2 and the paper's small radius
  std::vector<ImpactRun> dynamic;      // the small radius at U = 0.3 and 1 (quick tier: 1)
};

// A slow push: the largest window-mean force, where it occurs, and the largest deviation from
// the level-rise model over its gated depths (NaN where a run failed).
struct SlowPush {
  double F_max = NAN, at_depth = NAN, vs_level_rise = NAN;
};

// A dynamic push over the gated centre depths: the means of its force, of the line-load force
// and of the static (infinite-bath) force at the same rows.
struct DynamicPush {
  double U = NAN, push = NAN, line_load = NAN, static_force = NAN;
  double vs_line_load() const { return push / line_load - 1.0; }
  double excess() const { return push - static_force; }
};

struct PushResults {
  SlowPush slow_R02, slow_small;
  std::vector<DynamicPush> dynamic;  // in the order of dynamic_push_speeds
};

// The fixed-angle model's vertical force along its path: rows {beta, centre depth in an infinite
// bath, force, centre depth below the initial level of a bath of bath_width}.
Rows static_force_curve(double R, double theta, double bath_width = INFINITY);

void plan_pushes(PushRuns& p, const Impact& base, bool quick);
// Longest first (the slow push at the small radius).
std::vector<ImpactRun*> push_run_list(PushRuns& p);
// The report's tables (static_push*.dat, static_model*.dat, dynamic_push_R0.03.dat) and the
// numbers the gates take.
PushResults write_pushes(CaseContext& ctx, const PushRuns& p);
// static_Fmax_vs_Wmax, the level-rise gates at both radii, the line-load gates and the excess's
// fall; in the quick tier the U = 1 line-load gate.
void gate_pushes(CaseContext& ctx, const Impact& base, const PushResults& r);

}  // namespace fvpm::verify::vella
