#pragma once
// One cylinder impact (harness/impact_scene.hpp) as its own `fvpm run` process, and what the
// vella_impact case reads back from it: the outcome, its evidence and the body's trajectory. Each
// run lives in CASE_DATA/runs/TAG: a finished run of the same scene and build is read back as it
// stands and an interrupted one continues from its checkpoint (harness/run_folder.hpp).
#include <string>
#include <vector>

#include "harness/case.hpp"
#include "harness/impact_scene.hpp"
#include "harness/table.hpp"

namespace fvpm::verify {

struct ImpactRun {
  Impact in;
  std::string tag, outcome = "error", evidence, error;
  std::string resumed;  // "reused" or "continued"; empty: run whole
  double t_decided = -1, max_depth = 0, wall_seconds = 0;
  long steps = 0;
  int particles = 0;
  Rows trajectory;  // trajectory_columns: t, centre depth below the surface, velocity along g, force, contacts, liquid KE
  Rows speeds;      // bath alone: t, max particle speed
};

// A run of `base` at impact Froude number F, tagged TAG_F<F to 4 decimals.
ImpactRun make_run(const Impact& base, double F, const std::string& tag);
// 1 when the run finished with outcome `what` ("floats", "sinks"), else 0.
double outcome_is(const ImpactRun& r, const char* what);

// The program that runs the scenes: the `fvpm` of this build, or a stand-in that tests a case's
// logic in seconds (verification/stand_in/). A stand-in is named in every run's resume key, so
// its runs are never taken for the solver's.
struct SolverProgram {
  std::string path;
  bool stand_in = false;
};

// Runs every run of `runs` through the case's executor (harness/executor.hpp) and fills in what
// each read back (or its error). Each run holds its folder's lock while it runs; runs of one call
// take their places in the order given; callers side by side share the executor's places. A run
// that ends killed or stopped by a signal the harness did not send (Slurm preempting it, a time
// limit, an scancel) continues from its checkpoint.
void run_impacts(CaseContext& ctx, const SolverProgram& solver, const std::vector<ImpactRun*>& runs);

}  // namespace fvpm::verify
