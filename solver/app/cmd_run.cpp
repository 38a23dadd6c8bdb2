// `fvpm run SCENE.toml [--set k=v ...] --out DIR [--quiet] [--checkpoint-every N] [--restart FILE]
// [--walltime SECONDS]`
#include "cmd_run.hpp"

#include <signal.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "failure.hpp"
#include "fvpm/errors.hpp"
#include "fvpm/geometry.hpp"
#include "fvpm/probe.hpp"
#include "fvpm/scene.hpp"
#include "fvpm/simulation.hpp"

namespace {

volatile std::sig_atomic_t stop_signal = 0;

extern "C" void on_stop_signal(int sig) { stop_signal = sig; }  // only a flag: the run loop polls it

// SIGINT and SIGTERM ask the run loop to finish its step, checkpoint and stop. SA_RESETHAND: a
// second signal kills at once (the atomic writes keep every finished file whole). A signal ignored
// at start (nohup, background jobs of a non-interactive shell) stays ignored.
void install_stop_handlers() {
  for (int sig : {SIGINT, SIGTERM}) {
    struct sigaction old {};
    if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    sigaction(sig, &sa, nullptr);
  }
}

// One line even with --quiet: like an error, the caller must learn that the run is not complete.
int stopped_early(const fvpm::RunResult& r) {
  std::cerr << "stopped (" << r.stop_reason << ") at step " << r.steps << ", t = " << r.t_final
            << " s; continue with --restart " << r.checkpoint.string() << "\n";
  return r.stop == fvpm::StopKind::signal ? fvpm::exit_signal_base + r.stop_signal : fvpm::exit_walltime;
}

// Command-line values CLI11 lets through: NaN passes its PositiveNumber check.
void check_args(const RunArgs& args) {
  if (args.out.empty()) throw fvpm::InputError("fvpm run: --out is empty: name the output folder");
  if (!(std::isfinite(args.walltime) && args.walltime >= 0))
    throw fvpm::InputError(fmt::format("fvpm run: --walltime {}: must be a finite number of seconds > 0", args.walltime));
  if (args.restart_given && args.restart.empty())
    throw fvpm::InputError("fvpm run: --restart is empty: name the checkpoint file");
}

}  // namespace

int cmd_run(const RunArgs& args) {
  try {
    check_args(args);
    const fvpm::Scene scene = fvpm::load_scene(args.scene, args.sets);
    fvpm::RunOptions opt;
    opt.out_dir = args.out;
    opt.quiet = args.quiet;
    opt.checkpoint_every = args.checkpoint_every;
    opt.restart = args.restart;
    opt.walltime = args.walltime;
    opt.stop_signal = &stop_signal;
    install_stop_handlers();
    const fvpm::RunResult r = fvpm::run_simulation(scene, opt);
    if (r.stop == fvpm::StopKind::signal || r.stop == fvpm::StopKind::walltime) return stopped_early(r);
    if (!args.quiet) {
      std::cerr << "done: " << r.steps << " steps, " << r.state.size() << " particles, ";
      for (const auto& [label, value] : fvpm::final_progress(r)) std::cerr << label << " = " << value << ", ";
      std::cerr << r.particle_steps_per_second << " particle-steps/s\n";
    }
    return fvpm::exit_ok;
  } catch (...) {
    return report_failure("run", args.scene);
  }
}
