// `fvpm run SCENE.toml [--set k=v ...] --out DIR [--quiet] [--checkpoint-every N] [--restart FILE]
// [--walltime SECONDS]`
#include "cmd_run.hpp"

#include <signal.h>

#include <csignal>
#include <filesystem>
#include <iostream>

#include "fvpm/checkpoint.hpp"
#include "fvpm/geometry.hpp"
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
  return r.stop == fvpm::StopKind::signal ? exit_signal_base + r.stop_signal : exit_walltime;
}

}  // namespace

int cmd_run(const RunArgs& args) {
  constexpr int exit_ok = 0, exit_bad_input = 2, exit_io = 3, exit_unstable = 4;
  fvpm::Scene scene;
  try {
    scene = fvpm::load_scene(args.scene, args.sets);
  } catch (const fvpm::SceneError& e) {
    std::cerr << e.what() << "\n";
    return exit_bad_input;
  }
  if (args.out.empty()) {  // an empty folder name would run and write nothing
    std::cerr << "fvpm run: --out is empty: name the output folder\n";
    return exit_bad_input;
  }
  try {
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
    if (!args.quiet)
      std::cerr << "done: " << r.steps << " steps, " << r.state.size() << " particles, KE* = " << r.KE_star
                << ", eps_p = " << r.final.eps_p << ", " << r.particle_steps_per_second << " particle-steps/s\n";
    return exit_ok;
  } catch (const fvpm::CheckpointError& e) {  // names the file
    std::cerr << e.what() << "\n";
    return exit_bad_input;
  } catch (const fvpm::InstabilityError& e) {
    std::cerr << args.scene << ": " << e.what() << "\n";
    return exit_unstable;
  } catch (const fvpm::GeometryError& e) {
    std::cerr << args.scene << ": " << e.what() << "\n";
    return exit_bad_input;
  } catch (const std::invalid_argument& e) {
    std::cerr << args.scene << ": " << e.what() << "\n";
    return exit_bad_input;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "fvpm run: " << e.what() << "\n";
    return exit_io;
  } catch (const std::runtime_error& e) {  // output folder or file could not be written
    std::cerr << "fvpm run: " << e.what() << "\n";
    return exit_io;
  }
}
