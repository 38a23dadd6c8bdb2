#pragma once
// One cylinder impact (harness/impact_scene.hpp) as its own `fvpm run` process, and what the
// vella_impact case reads back from it: the outcome, its evidence and the body's trajectory. Each
// run lives in CASE_DATA/runs/TAG; with --resume a finished run of the same scene and build is read
// back as it stands and an interrupted one continues from its checkpoint (harness/run_resume.hpp).
#include <functional>
#include <string>
#include <vector>

#include "harness/case.hpp"
#include "harness/impact_scene.hpp"
#include "harness/table.hpp"

namespace fvpm::verify {

struct ImpactRun {
  Impact in;
  std::string tag, outcome = "error", evidence, error;
  std::string resumed;  // --resume: "reused" or "continued"; empty: run whole
  double expected_seconds = 0;  // scheduling only (run_impacts): the costliest waiting run starts first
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
// --resume never takes its runs for the solver's.
struct SolverProgram {
  std::string path;
  bool stand_in = false;
};

// Runs every run of `runs`, starting them in the order given, and fills in what each read back
// (or its error). At most two `fvpm run` processes run at once, whoever calls (the machine has two
// cores and each run is serial at these sizes), so independent callers running side by side share
// them: the waiting run with the largest expected_seconds first, then first come, first served. A
// run stopped by SIGINT or SIGTERM stops the whole program (exit 130 / 143): the user asked to
// stop, and --resume continues from the checkpoints.
void run_impacts(CaseContext& ctx, const SolverProgram& solver, const std::vector<ImpactRun*>& runs);

// Runs `callers` side by side, each calling run_impacts: no run starts before every caller has
// asked for its first or returned, so the first processes go to the runs with the largest
// expected_seconds whichever caller reached them first.
void run_impact_callers(const std::vector<std::function<void()>>& callers);

}  // namespace fvpm::verify
