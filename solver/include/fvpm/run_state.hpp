#pragma once
// The run loop's records, below both the loop (simulation.hpp) and what stores or writes them
// (checkpoint.hpp, run_output.hpp): how a run ended, its history rows, captures and result, and
// the state carried from one step to the next.
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "fvpm/diagnostics.hpp"

namespace fvpm {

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

// Everything the run loop carries from one step to the next, at the top of step `step` (before
// its first stage). A run starts from a default RunState with the scene's initial particles.
struct RunState {
  long step = 0;
  double t = 0;              // [s]
  double dt_first = 0;       // dt of step 0: the time-step collapse test is relative to it [s]
  double tau = 0;            // Rayleigh period measured at step 0 (t* in the history) [s]
  double wall_seconds = 0;   // wall time up to this state, across restarts [s]
  int next_snapshot = 0;     // index of the next .vtp snapshot
  ParticleState s;
  double body_max_depth = -1e300;  // BodyWatch::max_depth() so far [m]
  std::vector<HistoryRow> history;
  std::vector<std::pair<double, std::string>> snapshots;  // (t, file name) written so far
  // The last neighbour-list build (StageWork): empty before the first step.
  std::vector<double> x_built, y_built;
  std::vector<int> ghost_src;
};

}  // namespace fvpm
