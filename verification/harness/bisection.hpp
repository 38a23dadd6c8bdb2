#pragma once
// Critical Froude number by bisection: the impact floats below F_c and sinks above it.
// The driver only sees outcomes; how a trial is run (a `fvpm run` process per F, two side by side)
// is the caller's, so the bracketing logic is unit-tested on a synthetic boundary
// (verification/unit/test_bisection.cpp) instead of only inside the many-hour regime tier.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "harness/table.hpp"

namespace fvpm::verify {

// One run as the bisection sees it. Any outcome but "floats" or "sinks" ("open": stopped before it
// was decided; "error": the run failed) ends the bisection without a boundary.
struct Trial {
  double F = 0;
  std::string outcome;
  double wall_seconds = 0;
  bool decided() const { return outcome == "floats" || outcome == "sinks"; }
  bool sinks() const { return outcome == "sinks"; }
};

// Runs one or two trials at the given F side by side; returns them in the same order.
using RunTrials = std::function<std::vector<Trial>(const std::vector<double>& F)>;

struct BisectOptions {
  double width = 0.02;    // stop once hi - lo <= width * (lo + hi) / 2 (2%)
  double F_max = 12.0;    // an upper end never goes above this (c0 = 12 F sets the run's cost)
  double expand = 1.5;    // an end on the wrong side moves outward by this factor
  int max_expansions = 3;  // moves of an end before giving up (four batches in all)
  int max_rounds = 8;     // rounds of thirds; 3^8 is far more than any start bracket needs
};

struct BisectResult {
  double lo = NAN, hi = NAN;  // floats at lo, sinks at hi; NaN when no clean boundary was found
  std::vector<Trial> trials;  // every trial run, in order (given ends first)
  Rows progress;              // each time the bracket is valid or narrower: {wall, lo, hi}
  double wall = 0;            // a batch side by side costs its longest trial
  bool found() const { return std::isfinite(lo) && std::isfinite(hi); }
  double Fc() const { return 0.5 * (lo + hi); }
};

// True when `ends` are two decided trials, floats at the lower F and sinks at the higher.
bool ends_bracket(const std::vector<Trial>& ends);

// Starts from [lo, hi] (min(hi, F_max)). Its ends are run first, unless `ends` (two trials already
// made, floats then sinks) bracket the boundary, in which case they are the start. An end on the
// wrong side becomes the other end of the new bracket and only the moved end is run again. Then
// two trials per round at the bracket's thirds until it is narrower than opt.width. Fails (NaN
// bracket) on an undecided trial, a float at F_max, a boundary not bracketed after
// opt.max_expansions, or outcomes that are not monotone in F.
BisectResult bisect_critical(const RunTrials& run, double lo, double hi, const BisectOptions& opt = {},
                             const std::vector<Trial>& ends = {});

// ---- Has the boundary moved? F_c in a reference set-up (a) and a changed one (b) ----
// With F_c(a) in [a_lo, a_hi] and F_c(b) in [b_lo, b_hi] (an end of b may be open: -inf, +inf),
// F_c(b) / F_c(a) - 1 is at most `at_most` and at least `at_least` in magnitude:
// at_most = max(b_hi / a_lo - 1, 1 - b_lo / a_hi), at_least = max(b_lo / a_hi - 1, 1 - b_hi / a_lo, 0).
struct BoundaryMove {
  double at_most = NAN, at_least = NAN;
};
BoundaryMove boundary_move(double a_lo, double a_hi, double b_lo, double b_hi);

}  // namespace fvpm::verify
