#include "harness/impact_run.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fvpm/cloud_io.hpp"
#include "fvpm/output.hpp"
#include "fvpm/scene.hpp"
#include "harness/executor.hpp"
#include "harness/run_folder.hpp"

namespace fvpm::verify {

namespace {

// Every impact run writes a checkpoint this often [steps], so an interrupted tier loses at most a
// few minutes of each run when it continues (a checkpoint is 0.1-2 MB, milliseconds to write).
constexpr int checkpoint_every = 2000;

std::mutex print_mutex;

// Times a run that a signal of someone else's stopped (preemption, a time limit) is continued.
constexpr int max_continues = 20;

std::string run_key(const Scene& s, const SolverProgram& solver) {
  return resume_key(s) + (solver.stand_in ? fmt::format("stand_in_solver: {}\n", solver.path) : "");
}

// The solver's own exit status, which it leaves in the folder; a launcher that lost it (a job
// killed outright) reports its own status instead.
int solver_exit(const std::filesystem::path& dir, int launcher_status) {
  std::ifstream f(dir / "solver_exit");
  int code = 0;
  if (f >> code) return code;
  return launcher_status != 0 ? launcher_status : 127;
}

// One `fvpm run` of the scene in `dir` (fresh or from its checkpoint) through the executor; its
// exit status.
// `placed` is called once the executor has given the run its place.
int run_process(Executor& ex, const SolverProgram& solver, const std::filesystem::path& dir, const std::string& key,
                ResumeAction action, const std::function<void()>& placed = {}) {
  if (const int signal = ex.stopping()) return 128 + signal;  // the folder stays as the last run left it
  mark_run_started(dir, key, action);
  std::filesystem::remove(dir / "solver_exit");
  if (action == ResumeAction::fresh) std::filesystem::remove(dir / "log.txt");
  SolverCommand c{{solver.path, "run", (dir / "scene.toml").string(), "--out", dir.string(), "--quiet",
                   "--checkpoint-every", std::to_string(checkpoint_every)},
                  dir};
  if (action == ResumeAction::restart) c.argv.insert(c.argv.end(), {"--restart", (dir / "checkpoint.bin").string()});
  const int launched = ex.run(c, placed);
  if (ex.stopping() && !std::filesystem::exists(dir / "solver_exit")) return launched;  // stopped before it started
  const int rc = solver_exit(dir, launched);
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
  run.wall_seconds = j.at("wall_seconds_total").get<double>();  // a resumed run's processes together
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


// Where a run stands before it runs: its folder holds its scene and whatever this build already
// did there.
struct Prepared {
  std::filesystem::path dir;
  std::string key;
  ResumeAction action = ResumeAction::fresh;
};

Prepared prepare(const CaseContext& ctx, const SolverProgram& solver, const ImpactRun& run) {
  Prepared p;
  p.dir = ctx.data_dir() / "runs" / run.tag;
  Scene s = impact_scene(run.in);
  s.run.threads = ctx.executor().options().threads_per_run;  // not in the key: a run's numbers do not depend on it
  write_file_atomic(p.dir / "scene.toml", s.to_toml());
  p.key = run_key(s, solver);
  p.action = resume_action(p.dir, p.key);
  return p;
}

// A run stopped by a signal that the harness did not send, with a checkpoint to go on from.
bool continuable(const Executor& ex, const std::filesystem::path& dir, int rc) {
  return rc >= 128 && !ex.stopping() && std::filesystem::exists(dir / "checkpoint.bin");
}

// Runs the solver unless the run is finished already, then reads back what it wrote (or the error).
void run_impact(Executor& ex, const SolverProgram& solver, const Prepared& p, ImpactRun& run,
                const std::function<void()>& placed) {
  int rc = p.action == ResumeAction::reuse ? 0 : run_process(ex, solver, p.dir, p.key, p.action, placed);
  run.resumed = p.action == ResumeAction::reuse ? "reused" : p.action == ResumeAction::restart ? "continued" : "";
  for (int k = 0; k < max_continues && continuable(ex, p.dir, rc); ++k) {
    run.resumed = fmt::format("continued after exit {}", rc);
    rc = run_process(ex, solver, p.dir, p.key, ResumeAction::restart);
  }
  // A checkpoint fvpm refuses (exit 2: damaged, say) would be refused on every rerun: start afresh.
  if (p.action == ResumeAction::restart && rc == 2) {
    rc = run_process(ex, solver, p.dir, p.key, ResumeAction::fresh);
    run.resumed = "its checkpoint refused, run afresh";
  }
  if (ex.stopping()) return;  // the harness is stopping; the rerun continues this run
  try {
    if (rc != 0) throw std::runtime_error(fmt::format("fvpm run exited with status {} (see {})", rc, (p.dir / "log.txt").string()));
    read_back(p.dir, run);
  } catch (const std::exception& e) {
    run.error = e.what();
  }
  report(run);
}

// One run with its folder locked: a second caller of the same folder waits, then reads it back.
// `placed` is set once the run has its executor place, or needs none.
void locked_run(CaseContext& ctx, const SolverProgram& solver, ImpactRun& run, std::promise<void>& placed) {
  std::once_flag once;
  const std::function<void()> tell = [&] { std::call_once(once, [&] { placed.set_value(); }); };
  try {
    const auto dir = ctx.data_dir() / "runs" / run.tag;
    std::filesystem::create_directories(dir);
    const RunLock lock(dir, [&](const std::string& holder) {
      std::lock_guard<std::mutex> l(print_mutex);
      std::printf("  vella_impact: %s: waiting: %s\n", run.tag.c_str(), holder.c_str());
      std::fflush(stdout);
    });
    const Prepared p = prepare(ctx, solver, run);
    if (p.action == ResumeAction::reuse) tell();
    run_impact(ctx.executor(), solver, p, run, tell);
  } catch (const std::exception& e) {
    run.error = e.what();
    report(run);
  }
  tell();
}

}  // namespace

ImpactRun make_run(const Impact& base, double F, const std::string& tag) {
  ImpactRun r;
  r.in = base;
  r.in.F = F;
  r.tag = fmt::format("{}_F{:.4f}", tag, F);
  return r;
}

double outcome_is(const ImpactRun& r, const char* what) { return r.error.empty() && r.outcome == what ? 1.0 : 0.0; }

// Each run in its own thread; the next thread starts once the last has its place, so a call's runs
// take their places in the order given (longest first, as the cases list them).
void run_impacts(CaseContext& ctx, const SolverProgram& solver, const std::vector<ImpactRun*>& runs) {
  std::vector<std::promise<void>> placed(runs.size());
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    threads.emplace_back([&, k] { locked_run(ctx, solver, *runs[k], placed[k]); });
    placed[k].get_future().wait();
  }
  for (auto& t : threads) t.join();
}

}  // namespace fvpm::verify
