#pragma once
// The run loop's records, below both the loop (simulation.hpp) and what stores or writes them
// (checkpoint.hpp, run_output.hpp): how a run ended, its history rows, captures and result, and
// the state carried from one step to the next. The quantities of particular cases are the
// probes' (probe.hpp): named values here.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fvpm/diagnostics.hpp"
#include "fvpm/mirror.hpp"

namespace fvpm {

class Probe;

// How a run ended: t_end, max_steps and probe (a probe decided, e.g. the float/sink watch of a
// body) complete it; the others stop it early, after a checkpoint.
enum class StopKind { t_end, max_steps, walltime, signal, at_step, probe };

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
  double t = 0, dt = 0, wall = 0;
  DtLimiter limiter = DtLimiter::acoustic;
  Diagnostics d;
  // The first disc, when the scene has a [body]: centre, velocity, fluid force, contact points.
  Vec2 body_centre{0, 0}, body_velocity{0, 0}, body_force{0, 0};
  int body_contacts = 0;
  std::vector<double> probe;  // the probes' columns (RunResult::probe_columns names them)
};

// What one probe carries from step to step (Probe::saved), by the probe's name.
struct ProbeState {
  std::string name;
  std::vector<double> values;
};

struct RunResult {
  std::vector<HistoryRow> history;
  std::vector<Capture> captures;
  ParticleState state;  // final state
  Geometry geometry;    // and its geometry
  Primitives prim;
  Diagnostics final;
  double t_final = 0;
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
  std::vector<std::string> probe_columns;            // names of HistoryRow::probe
  std::vector<std::shared_ptr<const Probe>> probes;  // the enabled probes at the end (find_probe)

  // Probe column `name` of row h of this run; std::out_of_range when the run has no such column.
  double value(const HistoryRow& h, std::string_view name) const {
    const auto at = std::find(probe_columns.begin(), probe_columns.end(), name);
    if (at == probe_columns.end())
      throw std::out_of_range("the run has no probe column '" + std::string(name) + "': enable its [probe.*] section");
    return h.probe.at(static_cast<std::size_t>(at - probe_columns.begin()));
  }
  double final_value(std::string_view name) const { return value(history.back(), name); }
};

// Everything the run loop carries from one step to the next, at the top of step `step` (before
// its first stage). A run starts from a default RunState with the scene's initial particles.
struct RunState {
  long step = 0;
  double t = 0;              // [s]
  double dt_first = 0;       // dt of step 0: the time-step collapse test is relative to it [s]
  double wall_seconds = 0;   // wall time up to this state, across restarts [s]
  int next_snapshot = 0;     // index of the next .vtp snapshot
  ParticleState s;
  std::vector<ProbeState> probes;  // saved at a checkpoint, one per enabled probe
  std::vector<HistoryRow> history;
  std::vector<std::pair<double, std::string>> snapshots;  // (t, file name) written so far
  // The last neighbour-list build (StageWork): empty before the first step.
  std::vector<double> x_built, y_built;
  MirrorGhosts ghosts;
};

}  // namespace fvpm
