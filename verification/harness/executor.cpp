// Local and Slurm executors (executor.hpp).
#include "harness/executor.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "fvpm/scene.hpp"

extern char** environ;

namespace fvpm::verify {

namespace {

int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status); }

// The process runs in a group of its own, so a Ctrl-C at the terminal reaches only fvpm_verify,
// which decides what each run gets; and with INT and TERM unblocked and at their defaults.
int spawn_shell(const std::string& script, char* const* envp) {
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, both;
  sigemptyset(&none);
  sigemptyset(&both);
  sigaddset(&both, SIGINT);
  sigaddset(&both, SIGTERM);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &both);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);
  const char* argv[] = {"/bin/sh", "-c", script.c_str(), nullptr};
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, "/bin/sh", nullptr, &attr, const_cast<char* const*>(argv), envp);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) throw std::runtime_error(fmt::format("cannot start /bin/sh: {}", std::strerror(rc)));
  return pid;
}

int wait_for(int pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return 127;
  return exit_code(status);
}

// The solver's words, quoted, with its output appended to DIR/log.txt and its own exit status
// left in DIR/solver_exit: a launcher (sbatch, srun) may report the job's status its own way. The
// shell's trap keeps it alive through the TERM that Slurm sends the whole job, so it still
// records the solver's status (a trap, unlike an ignored signal, is not inherited by the solver).
std::string wrapped(const SolverCommand& c) {
  std::string words;
  for (const std::string& w : c.argv) words += shell_quote(w) + " ";
  const std::string exit_file = (c.dir / "solver_exit").string();
  return fmt::format("trap : INT TERM; {}>> {} 2>&1; echo $? > {}.tmp && mv {}.tmp {}", words,
                     shell_quote((c.dir / "log.txt").string()), shell_quote(exit_file), shell_quote(exit_file),
                     shell_quote(exit_file));
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t k = 0; (k = s.find(from, k)) != std::string::npos; k += to.size()) s.replace(k, from.size(), to);
}

class LocalExecutor : public Executor {
 public:
  using Executor::Executor;

 protected:
  int spawn(const SolverCommand& c, const std::string&) override { return spawn_shell("exec /bin/sh -c " + shell_quote(wrapped(c)), environ); }
  void cancel(int pgid, const std::string&, int signal) override { killpg(pgid, signal); }
};

// Every job is named after its run folder (sbatch and srun take the name from the environment
// too, so a launcher template need not name it); a cancel is `scancel --name`, which sends the
// job's processes SIGTERM, and the solver writes its checkpoint.
class SlurmExecutor : public Executor {
 public:
  using Executor::Executor;

 protected:
  int spawn(const SolverCommand& c, const std::string& name) override {
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e) env.emplace_back(*e);
    auto set = [&](const char* key, const std::string& value) {
      if (!value.empty()) env.push_back(fmt::format("{}={}", key, value));
    };
    set("SBATCH_JOB_NAME", name);
    set("SLURM_JOB_NAME", name);
    set("SBATCH_PARTITION", opt_.partition);
    set("SLURM_PARTITION", opt_.partition);
    set("SBATCH_ACCOUNT", opt_.account);
    set("SLURM_ACCOUNT", opt_.account);
    set("SBATCH_TIMELIMIT", opt_.time_limit);
    set("SLURM_TIMELIMIT", opt_.time_limit);
    std::vector<char*> envp;
    for (std::string& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);
    const std::string log = shell_quote((c.dir / "log.txt").string());
    return spawn_shell(fmt::format("{} >> {} 2>&1", expand_launcher(opt_, c, name), log), envp.data());
  }
  void cancel(int, const std::string& name, int) override {
    const int pid = spawn_shell("exec scancel --name=" + shell_quote(name), environ);
    wait_for(pid);
  }
};

int default_jobs(const ExecutorOptions& o) {
  if (o.jobs > 0) return o.jobs;
  if (o.kind == "slurm") return 64;
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  return std::max(1, std::max(1, cores) / std::max(1, o.threads_per_run));
}

}  // namespace

void check_executor_options(const ExecutorOptions& o) {
  if (o.kind != "local" && o.kind != "slurm")
    throw std::invalid_argument(fmt::format("--executor '{}': expected local or slurm", o.kind));
  if (o.jobs < 0) throw std::invalid_argument(fmt::format("--jobs {}: expected a count >= 1 (0: the default)", o.jobs));
  if (o.threads_per_run < 1)
    throw std::invalid_argument(fmt::format("--threads-per-run {}: expected a count >= 1", o.threads_per_run));
  if (o.kind == "slurm" && o.launcher.find("{cmd") == std::string::npos)
    throw std::invalid_argument(fmt::format("--launcher '{}': names neither {{cmd}} nor {{cmd_string}}", o.launcher));
}

Executor::Executor(ExecutorOptions o) : opt_(std::move(o)), jobs_(default_jobs(opt_)), places_(jobs_) {}

int Executor::run(const SolverCommand& c, const std::function<void()>& placed) {
  places_.acquire();
  if (placed) placed();
  if (const int s = stopping()) {
    places_.release();
    return 128 + s;
  }
  const std::string name = job_name(c.dir);
  int pid = -1;
  try {
    pid = spawn(c, name);
  } catch (...) {
    places_.release();
    throw;
  }
  {
    std::lock_guard<std::mutex> lock(m_);
    running_[pid] = name;
  }
  if (const int s = stopping()) cancel(pid, name, s);  // the interrupt came while it started
  const int rc = wait_for(pid);
  {
    std::lock_guard<std::mutex> lock(m_);
    running_.erase(pid);
  }
  places_.release();
  return rc;
}

void Executor::interrupt(int signal) {
  int none = 0;
  stop_signal_.compare_exchange_strong(none, signal);
  std::map<int, std::string> now;
  {
    std::lock_guard<std::mutex> lock(m_);
    now = running_;
  }
  for (const auto& [pgid, name] : now) cancel(pgid, name, signal);
}

int Executor::in_flight() const {
  std::lock_guard<std::mutex> lock(m_);
  return static_cast<int>(running_.size());
}

std::string Executor::describe() const {
  if (opt_.kind == "slurm")
    return fmt::format("slurm: at most {} jobs submitted at once, {} thread(s) each, launcher '{}'", jobs_,
                       opt_.threads_per_run, opt_.launcher);
  return fmt::format("local: at most {} solver processes at once, {} thread(s) each", jobs_, opt_.threads_per_run);
}

std::unique_ptr<Executor> make_executor(const ExecutorOptions& o) {
  check_executor_options(o);
  if (o.kind == "slurm") return std::make_unique<SlurmExecutor>(o);
  return std::make_unique<LocalExecutor>(o);
}

std::string job_name(const std::filesystem::path& dir) {
  return fmt::format("fvpm-{:016x}", fnv1a64(std::filesystem::absolute(dir).lexically_normal().string()));
}

std::string shell_quote(const std::string& word) {
  std::string q = "'";
  for (char ch : word) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

std::string expand_launcher(const ExecutorOptions& o, const SolverCommand& c, const std::string& name) {
  const std::string script = wrapped(c);
  std::string s = o.launcher;
  replace_all(s, "{cmd_string}", shell_quote("/bin/sh -c " + shell_quote(script)));
  replace_all(s, "{cmd}", "/bin/sh -c " + shell_quote(script));
  replace_all(s, "{threads}", std::to_string(o.threads_per_run));
  replace_all(s, "{name}", shell_quote(name));
  replace_all(s, "{dir}", shell_quote(c.dir.string()));
  replace_all(s, "{log}", shell_quote((c.dir / "log.txt").string()));
  return s;
}

void watch_signals(Executor& executor) {
  sigset_t both;
  sigemptyset(&both);
  sigaddset(&both, SIGINT);
  sigaddset(&both, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &both, nullptr);
  std::thread([&executor, both] {
    int sig = 0;
    sigwait(&both, &sig);
    const int n = executor.in_flight();
    std::fprintf(stderr, "fvpm_verify: %s: stopping %d run(s) in flight at their checkpoints; the same command continues them\n",
                 strsignal(sig), n);
    executor.interrupt(sig);
    // A second signal ends the wait at once.
    const timespec tick{0, 100'000'000};
    while (executor.in_flight() > 0)
      if (sigtimedwait(&both, nullptr, &tick) > 0) break;
    std::fflush(stdout);
    std::_Exit(128 + sig);
  }).detach();
}

}  // namespace fvpm::verify
