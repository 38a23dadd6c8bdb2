#include "harness/impact_run.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fvpm/cloud_io.hpp"
#include "fvpm/output.hpp"
#include "fvpm/scene.hpp"
#include "harness/run_resume.hpp"
#include "harness/workers.hpp"

namespace fvpm::verify {

namespace {

// Every impact run writes a checkpoint this often [steps], so an interrupted tier loses at most a
// few minutes of each run on --resume (a checkpoint is 0.1-2 MB, milliseconds to write).
constexpr int checkpoint_every = 2000;

std::mutex print_mutex;

// The exit code of a std::system call; a process killed by a signal counts as 128 + signal.
int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status); }

void stop_if_interrupted(int code, const std::filesystem::path& dir) {
  if (code != 130 && code != 143) return;
  std::lock_guard<std::mutex> lock(print_mutex);
  std::printf("  vella_impact: interrupted (exit %d in %s); rerun with --resume to continue\n", code, dir.c_str());
  std::fflush(stdout);
  std::_Exit(code);
}

std::string run_key(const Scene& s, const SolverProgram& solver) {
  return resume_key(s) + (solver.stand_in ? fmt::format("stand_in_solver: {}\n", solver.path) : "");
}

// The seed archive's equivalent-sources.txt (run_resume.hpp), at the archive's top beside the cases.
EquivalentSources equivalent_sources(const CaseContext& ctx) {
  if (ctx.seed_dir().empty()) return {};
  return load_equivalent_sources(ctx.seed_dir().parent_path() / "equivalent-sources.txt");
}

// One `fvpm run` of the scene in `dir` (fresh or from its checkpoint); its exit code.
int run_process(const SolverProgram& solver, const std::filesystem::path& dir, const std::string& key, ResumeAction action) {
  mark_run_started(dir, key, action);
  const bool restart = action == ResumeAction::restart;
  const std::string cmd = fmt::format(
      "'{}' run '{}' --out '{}' --quiet --checkpoint-every {}{} {} '{}' 2>&1", solver.path, (dir / "scene.toml").string(),
      dir.string(), checkpoint_every, restart ? fmt::format(" --restart '{}'", (dir / "checkpoint.bin").string()) : "",
      restart ? ">>" : ">", (dir / "log.txt").string());
  const int rc = exit_code(std::system(cmd.c_str()));
  stop_if_interrupted(rc, dir);
  mark_run_ended(dir, rc);
  return rc;
}

void report(const ImpactRun& run) {
  std::lock_guard<std::mutex> lock(print_mutex);
  std::printf("  vella_impact: %s: W = %g, F = %g: %s%s (%d particles, %ld steps, %.1f s%s%s)\n", run.tag.c_str(),
              run.in.W, run.in.F, run.error.empty() ? run.outcome.c_str() : "ERROR ",
              run.error.empty() ? "" : run.error.c_str(), run.particles, run.steps, run.wall_seconds,
              run.resumed.empty() ? "" : ", ", run.resumed.c_str());
  std::fflush(stdout);
}

// summary.json and history.csv of a finished run in `dir`.
void read_back(const std::filesystem::path& dir, ImpactRun& run) {
  std::ifstream in(dir / "summary.json");
  const auto j = nlohmann::json::parse(in);
  run.wall_seconds = j.at("wall_seconds_total").get<double>();  // a resumed run's sessions together
  run.steps = j.at("steps").get<long>();
  run.particles = j.at("particles").get<int>();
  if (!run.in.body) {
    const auto h = load_csv_columns(dir / "history.csv", {"t", "max_speed"});
    for (std::size_t k = 0; k < h[0].size(); ++k) run.speeds.push_back({h[0][k], h[1][k]});
    run.outcome = "at rest";
    return;
  }
  if (run.in.push_speed > 0) {
    run.outcome = "pushed";  // prescribed motion, no classifier: the force is the result
  } else {
    run.outcome = j.at("impact").at("outcome").get<std::string>();
    run.evidence = j.at("impact").at("evidence").get<std::string>();
    run.t_decided = j.at("impact").at("t_decided").get<double>();
    run.max_depth = j.at("impact").at("max_depth").get<double>();
  }
  const double datum = -j.at("hydrostatic_datum").get<double>();  // surface height (g along -y)
  const auto h = load_csv_columns(dir / "history.csv", {"t", "body_y", "body_v", "body_Fy", "body_contacts", "KE"});
  const double liquid = run.in.symmetry ? 2.0 : 1.0;  // KE of the modelled half -> the whole bath's
  for (std::size_t k = 0; k < h[0].size(); ++k)
    run.trajectory.push_back({h[0][k], datum - h[1][k], -h[2][k], h[3][k], h[4][k], liquid * h[5][k]});
}

// Where a run stands before it runs: its folder holds its scene and, with --resume, whatever this
// build (or an equivalent one) already did there, taken from the archive when that is further on.
struct Prepared {
  std::filesystem::path dir;
  std::string key;
  ResumeAction action = ResumeAction::fresh;
  bool seeded = false;
};

Prepared prepare(CaseContext& ctx, const SolverProgram& solver, const EquivalentSources& eq, const ImpactRun& run) {
  Prepared p;
  p.dir = ctx.data_dir() / "runs" / run.tag;
  std::filesystem::create_directories(p.dir);
  const Scene s = impact_scene(run.in);
  write_file_atomic(p.dir / "scene.toml", s.to_toml());
  p.key = run_key(s, solver);
  p.seeded = ctx.resume() && !ctx.seed_dir().empty() && seed_from_archive(p.dir, ctx.seed_dir() / "runs" / run.tag, p.key, eq);
  p.action = ctx.resume() ? resume_action(p.dir, p.key, eq) : ResumeAction::fresh;
  return p;
}

// Runs the solver unless the run is finished already, then reads back what it wrote (or the error).
void run_impact(const SolverProgram& solver, const Prepared& p, ImpactRun& run) {
  int rc = p.action == ResumeAction::reuse ? 0 : run_process(solver, p.dir, p.key, p.action);
  run.resumed = p.action == ResumeAction::reuse ? "reused" : p.action == ResumeAction::restart ? "continued" : "";
  if (p.seeded) run.resumed += " from the archive";
  // A checkpoint fvpm refuses (exit 2: damaged, say) would be refused on every resume: start afresh.
  if (p.action == ResumeAction::restart && rc == 2) {
    rc = run_process(solver, p.dir, p.key, ResumeAction::fresh);
    run.resumed = "its checkpoint refused, run afresh";
  }
  try {
    if (rc != 0) throw std::runtime_error(fmt::format("fvpm run exited with status {} (see {})", rc, (p.dir / "log.txt").string()));
    read_back(p.dir, run);
  } catch (const std::exception& e) {
    run.error = e.what();
  }
  report(run);
}

Slots solver_processes{2};

}  // namespace

ImpactRun make_run(const Impact& base, double F, const std::string& tag) {
  ImpactRun r;
  r.in = base;
  r.in.F = F;
  r.tag = fmt::format("{}_F{:.4f}", tag, F);
  return r;
}

double outcome_is(const ImpactRun& r, const char* what) { return r.error.empty() && r.outcome == what ? 1.0 : 0.0; }

// A finished run is read back at once: it needs no solver process, so a resumed bisection replays
// its finished rounds without queuing behind other callers' runs of hours.
void run_impacts(CaseContext& ctx, const SolverProgram& solver, const std::vector<ImpactRun*>& runs) {
  const EquivalentSources eq = equivalent_sources(ctx);
  std::vector<Prepared> prepared(runs.size());
  std::vector<std::size_t> to_run;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    prepared[k] = prepare(ctx, solver, eq, *runs[k]);
    if (prepared[k].action == ResumeAction::reuse)
      run_impact(solver, prepared[k], *runs[k]);
    else
      to_run.push_back(k);
  }
  std::vector<std::size_t*> jobs;
  for (std::size_t& k : to_run) jobs.push_back(&k);
  run_on_slots(jobs, solver_processes, [&](std::size_t& k) { run_impact(solver, prepared[k], *runs[k]); },
               [&](const std::size_t& k) { return runs[k]->expected_seconds; });
}

void run_impact_callers(const std::vector<std::function<void()>>& callers) { run_concurrently(callers, &solver_processes); }

}  // namespace fvpm::verify
