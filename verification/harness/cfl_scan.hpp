#pragma once
// Where a scene goes unstable as its CFL number grows (the stability case, "CFL limit"): runs of the
// same scene at several run.cfl values, each to its t_end or to the solver's instability stop
// (InstabilityError: non-finite or non-positive state, dt collapse, a centre reaching a solid;
// what `fvpm run` reports with exit 4). Probes: the default, margin x default and cfl_max, then
// bisection of the bracket between the largest stable and the smallest unstable value. Stability
// need not be monotone in CFL, so the margin is read conservatively: the largest stable value
// below the smallest unstable one.
#include <limits>
#include <string>
#include <vector>

#include "fvpm/scene.hpp"

namespace fvpm::verify {

struct CflProbe {
  double cfl = 0;
  bool stable = false;
  long steps = 0;          // steps of a stable run
  double wall_seconds = 0;
  std::string diagnosis;   // the instability message, empty when stable
  // Of a stable run: where it ended (t_end, or the float/sink decision with a body) and the
  // classifier's outcome (open | floats | sinks; "open" without a body).
  double t_final = std::numeric_limits<double>::quiet_NaN();
  std::string outcome;
};

struct CflScan {
  std::string name;
  double cfl_default = 0;
  std::vector<CflProbe> probes;  // in the order they ran
  // Smallest CFL that went unstable (infinity when none did).
  double unstable_min() const;
  // Largest stable CFL below unstable_min() (0 when none).
  double stable_max() const;
};

// One run of base at this CFL, to its end (stable) or to the instability stop; prints one line.
CflProbe cfl_probe(const std::string& name, const Scene& base, double cfl);

// base: the scene at its default CFL (base.run.cfl), with its end time set. rounds: bisection steps
// after the three fixed probes. done: probes of base already run (e.g. the default run of another
// study, or a cheaper tier's part of the scan); a fixed probe among them is not run again.
CflScan scan_cfl(const std::string& name, const Scene& base, double margin, double cfl_max, int rounds,
                 const std::vector<CflProbe>& done = {});

}  // namespace fvpm::verify
