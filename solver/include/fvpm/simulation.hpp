#pragma once
// One run of a scene: set-up, time loop, diagnostics, outputs. Used by `fvpm run` and, in
// process, by the verification cases.
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "fvpm/diagnostics.hpp"
#include "fvpm/scene.hpp"

namespace fvpm {

struct RunOptions {
  std::filesystem::path out_dir;  // empty: keep results in memory only
  bool quiet = false;             // no progress line, no timer table
  std::vector<double> capture_times;  // [s] keep the particle positions at these times in memory
  // Checkpoints (checkpoint.hpp) go to out_dir/checkpoint.bin, every checkpoint_every steps and
  // whenever the run stops early (walltime, stop_at_step, stop_signal).
  long checkpoint_every = 0;      // [steps] 0: only when stopping early
  std::filesystem::path restart;  // continue from this checkpoint (it must be of this scene)
  double walltime = 0;            // [s] > 0: stop with a checkpoint before this much wall time
  long stop_at_step = -1;         // >= 0: stop with a checkpoint at the start of this step
  // Non-zero (a signal number, set by the caller's signal handler): finish the step in progress,
  // checkpoint, write the outputs so far and stop. The library installs no handler itself.
  const volatile std::sig_atomic_t* stop_signal = nullptr;
};

// How a run ended: t_end, max_steps and body_decided (the float/sink classifier of a [body]
// decided, body_watch.hpp) complete it; the others stop it early, after a checkpoint.
enum class StopKind { t_end, max_steps, walltime, signal, at_step, body_decided };

// Particle positions and free-surface flags at one time, for figures; velocity, density and mass
// too, so a case can form energies at that time (the history rows hold only sums).
struct Capture {
  double t = 0;
  std::vector<double> x, y;
  std::vector<std::uint8_t> free_surface;
  std::vector<double> body;  // ParticleState::body at that time
  std::vector<double> u, v, rho, m;
};

struct HistoryRow {
  double t = 0, t_star = 0, dt = 0, KE_star = 0, u_star = 0, wall = 0;
  DtLimiter limiter = DtLimiter::acoustic;
  Diagnostics d;
  // The first disc, when the scene has a [body]: centre, velocity, fluid force, contact points.
  Vec2 body_centre{0, 0}, body_velocity{0, 0}, body_force{0, 0};
  int body_contacts = 0;
};

// Float/sink result of a scene with a dynamic [body] and body.sink_depth > 0 (body_watch.hpp).
struct ImpactResult {
  bool watched = false;
  std::string outcome = "open";  // open | floats | sinks
  double t_decided = -1, max_depth = 0, datum = 0;
  std::string evidence;
};

struct RunResult {
  std::vector<HistoryRow> history;
  std::vector<Capture> captures;
  ParticleState state;  // final state
  Geometry geometry;    // and its geometry
  Primitives prim;
  Diagnostics final;
  double t_final = 0, tau = 0, E_surface = 0;  // tau: Rayleigh period (eq. 18); E_surface: KE* scale
  double KE_star = 0, u_star = 0;
  long steps = 0;
  double wall_seconds = 0, particle_steps_per_second = 0;  // this process (the phase timers' span)
  double wall_seconds_before = 0;  // a restarted run's wall time before this process (from its checkpoint)
  int threads = 1;
  PhaseTimers timers;
  StopKind stop = StopKind::t_end;
  int stop_signal = 0;               // the signal, for StopKind::signal
  std::string stop_reason;           // "t_end", "max_steps", "walltime", "stop_at_step", "signal SIGINT", ...
  long first_step = 0;               // > 0 after a restart
  long neighbour_builds = 0;         // in this process
  std::filesystem::path checkpoint;  // last checkpoint written; empty: none
  ImpactResult impact;
};

// Physics settings of a scene.
PhysicsConfig physics_config(const Scene& scene);

// Runs the scene. Throws InstabilityError (after writing a last snapshot when out_dir is set),
// CheckpointError for a restart file that is refused (before anything is written).
RunResult run_simulation(const Scene& scene, const RunOptions& options = {});

}  // namespace fvpm
