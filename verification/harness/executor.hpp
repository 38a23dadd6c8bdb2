#pragma once
// Where solver processes run. The harness decides which runs a case needs (a bisection's next
// round, say); an executor runs each one and the harness reads the result back from the run's
// folder. Two executors:
// - local: at most `jobs` processes at once on this machine (a counting semaphore);
// - slurm: each run is a Slurm job, submitted through a launcher template and waited on; at most
//   `jobs` submitted at once, Slurm decides where and when they run.
// A signal to fvpm_verify (Ctrl-C, SIGTERM) is passed on to every run in flight (local: the
// signal to its process group; Slurm: scancel), whose solver writes its checkpoint; the harness
// then exits 130 / 143 and a rerun continues each run from its checkpoint.
#include <atomic>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <semaphore>
#include <string>
#include <vector>

namespace fvpm::verify {

struct ExecutorOptions {
  std::string kind = "local";  // local | slurm
  int jobs = 0;                // runs in flight at once; 0: local the core count / threads_per_run, slurm 64
  int threads_per_run = 1;     // the solver's run.threads (and Slurm's --cpus-per-task)
  // Slurm: the command that runs one job and returns its exit status. Placeholders: {cmd} (the
  // solver command as shell words), {cmd_string} (the same as one shell word), {threads}, {name}
  // (the job name, unique per run folder), {dir} (the run folder), {log} (its log.txt).
  std::string launcher =
      "sbatch --wait --quiet --job-name={name} --ntasks=1 --cpus-per-task={threads} --open-mode=append "
      "--output={log} --wrap={cmd_string}";
  std::string partition, account, time_limit;  // Slurm: --partition, --account, --time; empty: the site's default
};

// Throws std::invalid_argument naming the option of a value that cannot work.
void check_executor_options(const ExecutorOptions& o);

// One solver process: its argument words (argv[0] the program) and its run folder.
struct SolverCommand {
  std::vector<std::string> argv;
  std::filesystem::path dir;
};

class Executor {
 public:
  explicit Executor(ExecutorOptions o);
  virtual ~Executor() = default;
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  const ExecutorOptions& options() const { return opt_; }
  int jobs() const { return jobs_; }
  // Runs the command once a place is free (then calls `placed`), its output appended to
  // DIR/log.txt; its exit status (128 + signal for a process killed by one).
  int run(const SolverCommand& c, const std::function<void()>& placed = {});
  // Passes `signal` on to every run in flight and makes stopping() true; from the signal watcher.
  void interrupt(int signal);
  // The signal that stopped the harness; 0 while none has.
  int stopping() const { return stop_signal_.load(); }
  // Runs in flight.
  int in_flight() const;
  std::string describe() const;

 protected:
  // Starts the process group for `c` and returns its pid (the one to signal or wait for).
  virtual int spawn(const SolverCommand& c, const std::string& name) = 0;
  // Stops the run `name` whose process group is `pgid`.
  virtual void cancel(int pgid, const std::string& name, int signal) = 0;

  ExecutorOptions opt_;
  int jobs_;

 private:
  std::counting_semaphore<1 << 20> places_;
  mutable std::mutex m_;
  std::map<int, std::string> running_;  // pgid -> job name
  std::atomic<int> stop_signal_{0};
};

// The executor the options name.
std::unique_ptr<Executor> make_executor(const ExecutorOptions& o);

// The Slurm job name of a run folder: fvpm- and 16 hex digits of its absolute path's hash.
std::string job_name(const std::filesystem::path& dir);
// `word` quoted for /bin/sh.
std::string shell_quote(const std::string& word);
// The launcher template with its placeholders filled in.
std::string expand_launcher(const ExecutorOptions& o, const SolverCommand& c, const std::string& name);

// Blocks SIGINT and SIGTERM in this thread (call before any other thread starts, so every thread
// inherits it) and starts a thread that waits for them and calls executor.interrupt; once no run is
// in flight any more it ends the process with 128 + the signal. Processes the executors start
// have both unblocked.
void watch_signals(Executor& executor);

}  // namespace fvpm::verify
