// fvpm_verify: runs the registered verification cases and writes <out>/results.json.
// Exit status: 0 all gates passed; 1 a gate failed (or none ran), or an internal error (its message
// says so); 2 bad command line or --cases folder; 3 --out cannot be created or written; 130 / 143
// stopped by SIGINT / SIGTERM (the runs in flight stopped at their checkpoints; the same command
// continues them).
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fvpm/output.hpp"
#include "fvpm/run_info.hpp"
#include "fvpm/scene.hpp"
#include "harness/case.hpp"
#include "harness/executor.hpp"

namespace fs = std::filesystem;
using namespace fvpm::verify;

namespace {

// NaN and inf are not JSON; store null so readers see "no value" rather than a parse error.
// ordered_json keeps the keys in the documented order for people reading the file.
using Json = nlohmann::ordered_json;
Json number_or_null(double x) { return std::isfinite(x) ? Json(x) : Json(); }

// Each case's scene files (every *.toml of its folder but gates.toml) by name, with their resolved
// scene hash (the hash in summary.json and resume.key; `fvpm check` prints it).
using SceneHashes = std::map<std::string, Json>;
Json scene_hashes(const fs::path& folder) {
  std::map<std::string, std::string> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (e.path().extension() == ".toml" && e.path().filename() != "gates.toml")
      found[e.path().filename().string()] = fvpm::hash_hex(fvpm::load_scene(e.path().string()).scene_hash());
  Json j = Json::object();
  for (const auto& [name, hash] : found) j[name] = hash;
  return j;
}

// Rewritten after every case (a temporary file renamed over it), so a crash or timeout later keeps what already ran.
void write_results(const fs::path& out, const std::vector<GateResult>& results, const std::string& tier,
                   const SceneHashes& scenes = {}) {
  Json j = Json::array();
  // Every entry names the build that computed it, so a report made later from another checkout
  // still says which code the numbers are of.
  const fvpm::RunInfo build = fvpm::run_info();
  for (const auto& r : results)
    j.push_back({{"case", r.case_name}, {"gate", r.gate}, {"value", number_or_null(r.value)},
                 {"op", r.op}, {"threshold", number_or_null(r.threshold)}, {"pass", r.pass},
                 {"why", r.why}, {"source", r.source}, {"tier", tier}, {"revision", build.git_revision},
                 {"source_hash", build.source_hash},
                 {"build", fmt::format("{} {} {}", build.compiler, build.flags, build.build_type)},
                 {"scenes", scenes.count(r.case_name) ? scenes.at(r.case_name) : Json::object()}});
  fvpm::write_file_atomic(out / "results.json", j.dump(2) + "\n");
  // The same gates as a Markdown table (the gates table of docs/verification.md points here).
  std::string md = "| case | gate | value | op | threshold | result | why |\n|---|---|---|---|---|---|---|\n";
  auto cell = [](std::string t) {
    for (size_t k = 0; (k = t.find('|', k)) != std::string::npos; k += 2) t.replace(k, 1, "\\|");
    return t;
  };
  for (const auto& r : results)
    md += fmt::format("| {} | {} | {:.4g} | {} | {:.4g} | {} | {} |\n", r.case_name, r.gate, r.value,
                      r.op == "<=" ? "&le;" : r.op == ">=" ? "&ge;" : r.op, r.threshold, r.pass ? "PASS" : "FAIL", cell(r.why));
  fvpm::write_file_atomic(out / "results.md", md);
}

// One case's gates; an exception from the case, or no gate at all, is a failed gate "ran".
std::vector<GateResult> run_case(const CaseInfo& c, Tier tier, const fs::path& out, const fs::path& cases_dir,
                                 Executor& executor) {
  try {
    const fs::path gates = c.folder.empty() ? cases_dir / c.name / "gates.toml" : c.folder / "gates.toml";
    CaseContext ctx(c.name, tier, out, gates, &executor);
    try {
      c.run(ctx);
      // A case that states no gate verifies nothing; count that as a failure, not a pass.
      if (ctx.results().empty()) ctx.fail("ran", "case evaluated no gates");
    } catch (const std::exception& e) {
      ctx.fail("ran", e.what());
    } catch (...) {
      ctx.fail("ran", "unknown exception");
    }
    return ctx.results();
  } catch (const std::exception& e) {  // the context itself failed (e.g. data folder)
    fmt::print("FAIL {} ran: {}\n", c.name, e.what());
    return {{c.name, "ran", "", e.what(), "harness", NAN, NAN, false}};
  }
}

// Cases named with --case run in the order named, once each (`make regime` puts its longest
// case first); without --case every case of the tier runs, by name. A study runs only in its own
// tier. An unknown name, or a study named outside its tier, is an error (nothing).
std::optional<std::vector<CaseInfo>> select_cases(const std::vector<CaseInfo>& cases, const std::vector<std::string>& selected,
                                                  Tier tier) {
  auto find = [&](const std::string& name) {
    return std::find_if(cases.begin(), cases.end(), [&](const CaseInfo& c) { return c.name == name; });
  };
  auto in_tier = [&](const CaseInfo& c) { return !c.only_tier || *c.only_tier == tier; };
  for (const auto& name : selected) {
    const auto c = find(name);
    if (c == cases.end()) {
      fmt::print(stderr, "fvpm_verify: unknown case '{}' (see --list)\n", name);
      return std::nullopt;
    }
    if (!in_tier(*c)) {
      fmt::print(stderr, "fvpm_verify: '{}' runs in the {} tier only (see --list)\n", name, tier_name(*c->only_tier));
      return std::nullopt;
    }
  }
  std::vector<CaseInfo> to_run;
  if (selected.empty()) std::copy_if(cases.begin(), cases.end(), std::back_inserter(to_run), in_tier);
  for (const auto& name : selected)
    if (std::none_of(to_run.begin(), to_run.end(), [&](const CaseInfo& c) { return c.name == name; }))
      to_run.push_back(*find(name));
  return to_run;
}

// The command line.
struct Options {
  std::string tier_name = "quick", out_dir, cases_dir = FVPM_SOURCE_DIR "/verification/cases";
  std::vector<std::string> selected;
  bool list = false;
  ExecutorOptions executor;
};

// Where the solver processes of a case run (vella_impact; the other cases run in this process).
void add_executor_options(CLI::App& app, ExecutorOptions& e) {
  const char* group = "Solver processes";
  app.add_option("--executor", e.kind, "local (this machine) or slurm (one Slurm job per run)")
      ->check(CLI::IsMember({"local", "slurm"}))
      ->group(group);
  app.add_option("--jobs", e.jobs, "runs in flight at once (default: local, cores / threads per run; slurm, 64)")
      ->check(CLI::NonNegativeNumber)
      ->group(group);
  app.add_option("--threads-per-run", e.threads_per_run, "OpenMP threads of each solver run (Slurm: --cpus-per-task)")
      ->check(CLI::PositiveNumber)
      ->group(group);
  app.add_option("--launcher", e.launcher,
                 "slurm: the command that runs one job and waits for it; {cmd} the solver command as words, "
                 "{cmd_string} as one word, {threads}, {name}, {dir}, {log}")
      ->capture_default_str()
      ->group(group);
  app.add_option("--partition", e.partition, "slurm: the partition (SBATCH_PARTITION, SLURM_PARTITION)")->group(group);
  app.add_option("--account", e.account, "slurm: the account (SBATCH_ACCOUNT, SLURM_ACCOUNT)")->group(group);
  app.add_option("--time", e.time_limit,
                 "slurm: each job's time limit (SBATCH_TIMELIMIT, SLURM_TIMELIMIT); a run stopped at it continues from "
                 "its checkpoint in the next job")
      ->group(group);
}

void add_options(CLI::App& app, Options& o) {
  add_executor_options(app, o.executor);
  app.add_option("--tier", o.tier_name,
                 "quick (minutes, ctest), full (paper resolutions) or regime (full plus the regime-diagram sweeps)")
      ->check(CLI::IsMember({"quick", "full", "regime"}));
  app.add_option("--out", o.out_dir, "output folder: <out>/<case>/ data and <out>/results.json");
  app.add_option("--case", o.selected, "run only these cases, in this order (repeatable); default all, by name");
  app.add_option("--cases", o.cases_dir, "folder of the case folders, each with its gates.toml")->capture_default_str();
  app.add_flag("--list", o.list, "list the registered cases and exit");
}

// The registered cases by name (registry order depends on link order; sorted, runs are
// reproducible); none if a name is registered twice.
std::optional<std::vector<CaseInfo>> sorted_cases() {
  auto cases = case_registry();
  std::sort(cases.begin(), cases.end(), [](const CaseInfo& a, const CaseInfo& b) { return a.name < b.name; });
  for (std::size_t i = 1; i < cases.size(); ++i)
    if (cases[i].name == cases[i - 1].name) {
      fmt::print(stderr, "fvpm_verify: case '{}' is registered twice\n", cases[i].name);
      return std::nullopt;
    }
  return cases;
}

Tier tier_of(const Options& o) {
  return o.tier_name == "regime" ? Tier::regime : o.tier_name == "full" ? Tier::full : Tier::quick;
}

// The options that need each other; false after printing why not.
// 0 when the options can be used, else the exit code, after a one-line message: checked before
// anything runs.
int options_refused(const Options& o) {
  std::error_code ec;
  if (o.out_dir.empty()) {
    fmt::print(stderr, "fvpm_verify: --out DIR is required (see --help)\n");
    return 2;
  }
  if (!fs::is_directory(o.cases_dir, ec)) {
    fmt::print(stderr, "fvpm_verify: --cases '{}': not a folder of case folders\n", o.cases_dir);
    return 2;
  }
  if (fs::is_symlink(o.out_dir, ec) || (fs::exists(o.out_dir, ec) && !fs::is_directory(o.out_dir, ec))) {
    fmt::print(stderr, "fvpm_verify: --out '{}' exists and is not a folder\n", o.out_dir);
    return 3;
  }
  fs::create_directories(o.out_dir, ec);
  if (ec || access(o.out_dir.c_str(), W_OK) != 0) {
    fmt::print(stderr, "fvpm_verify: --out '{}': cannot create or write: {}\n", o.out_dir,
               ec ? ec.message() : std::string(std::strerror(errno)));
    return 3;
  }
  return 0;
}

// Runs the cases in order, rewriting results.json after each; every gate's result.
std::vector<GateResult> run_cases(const std::vector<CaseInfo>& to_run, const Options& o, Executor& executor) {
  const Tier tier = tier_of(o);
  const fs::path out = o.out_dir;
  fs::create_directories(out);
  fmt::print("fvpm_verify: solver processes: {}\n", executor.describe());
  std::vector<GateResult> all;
  SceneHashes scenes;
  for (const auto& c : to_run) {
    scenes[c.name] = scene_hashes(c.folder.empty() ? fs::path(o.cases_dir) / c.name : c.folder);
    fmt::print("== {} ({} tier): {}\n", c.name, o.tier_name, c.description);
    std::fflush(stdout);
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<GateResult> got = run_case(c, tier, out, o.cases_dir, executor);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (executor.stopping()) return {};  // what the case saw after the stop is not a result
    fmt::print("== {}: {:.2f} s wall\n", c.name, seconds);
    std::fflush(stdout);
    all.insert(all.end(), got.begin(), got.end());
    write_results(out, all, o.tier_name, scenes);
  }
  if (all.empty()) write_results(out, all, o.tier_name);  // still leave a (empty) results.json
  return all;
}

// Runs the selected cases on the chosen executor; the exit status.
int verify(const std::vector<CaseInfo>& to_run, const Options& o) {
  std::unique_ptr<Executor> executor;
  try {
    executor = make_executor(o.executor);
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "fvpm_verify: {}\n", e.what());
    return 2;
  }
  watch_signals(*executor);  // before any thread starts: every thread inherits the blocked signals
  const std::vector<GateResult> all = run_cases(to_run, o, *executor);
  if (const int signal = executor->stopping()) return 128 + signal;
  const auto passed = std::count_if(all.begin(), all.end(), [](const GateResult& r) { return r.pass; });
  const auto failed = static_cast<long>(all.size()) - passed;
  fmt::print("{} passed, {} failed\n", passed, failed);
  return (failed > 0 || all.empty()) ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fvpm verification harness: runs cases, evaluates gates from verification/cases/<case>/gates.toml"};
  Options o;
  add_options(app, o);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help is 0; every command-line error is 2
  }
  const auto cases = sorted_cases();
  if (!cases) return 2;
  if (o.list) {
    for (const auto& c : *cases)
      fmt::print("{:<24} {}{}\n", c.name, c.only_tier ? fmt::format("[{} tier only] ", tier_name(*c.only_tier)) : "",
                 c.description);
    return 0;
  }
  const auto to_run = select_cases(*cases, o.selected, tier_of(o));
  if (!to_run) return 2;
  if (const int refused = options_refused(o)) return refused;
  try {
    return verify(*to_run, o);
  } catch (const fs::filesystem_error& e) {  // results.json or a run folder could not be written
    fmt::print(stderr, "fvpm_verify: {}\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    fmt::print(stderr, "fvpm_verify: internal error (a bug: please report it with the command): {}\n", e.what());
    return 1;
  }
}
