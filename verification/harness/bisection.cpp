#include "harness/bisection.hpp"

#include <algorithm>

namespace fvpm::verify {

namespace {

// Runs one batch side by side and books it; false when a trial is missing or undecided.
bool run_batch(const RunTrials& run, const std::vector<double>& F, BisectResult& b, std::vector<Trial>& out) {
  out = run(F);
  double longest = 0;
  for (const Trial& t : out) {
    b.trials.push_back(t);
    longest = std::max(longest, t.wall_seconds);
  }
  b.wall += longest;
  return out.size() == F.size() && std::all_of(out.begin(), out.end(), [](const Trial& t) { return t.decided(); });
}

void record(BisectResult& b) { b.progress.push_back({b.wall, b.lo, b.hi}); }

BisectResult failed(BisectResult b) {
  b.lo = b.hi = NAN;
  return b;
}

// Moves [b.lo, b.hi] until lo floats and hi sinks. A wrong-side end is itself the other end of the
// new bracket (sinking at lo: F_c is below lo; floating at hi: above hi), so only the moved end runs.
bool bracket(const RunTrials& run, BisectResult& b, const BisectOptions& opt) {
  std::vector<double> pending{b.lo, b.hi};
  for (int move = 0;; ++move) {
    std::vector<Trial> t;
    if (!run_batch(run, pending, b, t)) return false;
    bool lo_floats = true, hi_sinks = true;
    for (const Trial& x : t) {
      if (x.F == b.lo) lo_floats = !x.sinks();
      if (x.F == b.hi) hi_sinks = x.sinks();
    }
    if (lo_floats && hi_sinks) return true;
    if (!lo_floats && !hi_sinks) return false;  // sinks at lo, floats at hi: not monotone in F
    if (move == opt.max_expansions) return false;
    if (!lo_floats) {
      b.hi = b.lo;
      b.lo /= opt.expand;
      pending = {b.lo};
    } else {
      if (b.hi >= opt.F_max) return false;  // floats at F_max: no boundary below it
      b.lo = b.hi;
      b.hi = std::min(opt.expand * b.hi, opt.F_max);
      pending = {b.hi};
    }
  }
}

}  // namespace

bool ends_bracket(const std::vector<Trial>& ends) {
  return ends.size() == 2 && ends[0].outcome == "floats" && ends[1].sinks() && ends[0].F < ends[1].F;
}

BisectResult bisect_critical(const RunTrials& run, double lo, double hi, const BisectOptions& opt,
                             const std::vector<Trial>& ends) {
  BisectResult b;
  if (ends_bracket(ends)) {
    b.lo = ends[0].F;
    b.hi = ends[1].F;
    b.trials = ends;
    b.wall = std::max(ends[0].wall_seconds, ends[1].wall_seconds);
  } else {
    b.lo = lo;
    b.hi = std::min(hi, opt.F_max);
    if (!(b.lo > 0 && b.lo < b.hi) || !bracket(run, b, opt)) return failed(b);
  }
  record(b);
  for (int round = 0; b.hi - b.lo > opt.width * b.Fc() && round < opt.max_rounds; ++round) {
    const double f1 = b.lo + (b.hi - b.lo) / 3.0, f2 = b.lo + 2.0 * (b.hi - b.lo) / 3.0;
    std::vector<Trial> t;
    if (!run_batch(run, {f1, f2}, b, t)) return failed(b);
    const bool s1 = t[0].sinks(), s2 = t[1].sinks();
    if (s1 && !s2) return failed(b);  // sinks at f1, floats at f2: not monotone in F
    if (s1) {
      b.hi = f1;
    } else if (s2) {
      b.lo = f1;
      b.hi = f2;
    } else {
      b.lo = f2;
    }
    record(b);
  }
  return b;
}

BoundaryMove boundary_move(double a_lo, double a_hi, double b_lo, double b_hi) {
  return {std::max(b_hi / a_lo - 1.0, 1.0 - b_lo / a_hi), std::max({b_lo / a_hi - 1.0, 1.0 - b_hi / a_lo, 0.0})};
}

}  // namespace fvpm::verify
