// run_simulation: one run's set-up, step loop and end (class Run). What the run writes, and in
// what format, is in run_output.cpp; this file decides when.
#include "fvpm/simulation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <omp.h>

#include "fvpm/checkpoint.hpp"
#include "fvpm/file_lock.hpp"
#include "fvpm/integrator.hpp"
#include "fvpm/output.hpp"
#include "fvpm/parallel.hpp"
#include "fvpm/probe.hpp"
#include "fvpm/run_info.hpp"
#include "fvpm/setup.hpp"
#include "fvpm/vtk.hpp"
#include "run_output.hpp"

namespace fvpm {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Stops at the first non-physical value with the particle and quantity that showed it.
// The scan runs in parallel and reports the lowest such index (an integer min: thread-free).
void check_state(const ParticleState& s, const StageWork& w, long step, double t) {
  const int n = s.size();
  auto bad = [&](int i) {
    return !std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !(w.geo.V[i] > 0.0) || !(w.prim.rho[i] > 0.0) ||
           !std::isfinite(w.prim.rho[i]) || !std::isfinite(w.prim.u[i]) || !std::isfinite(w.prim.v[i]);
  };
  for (int i = parallel_first(n, bad); i < n; ++i) {
    const char* what = nullptr;
    double value = 0;
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) { what = "position"; value = s.x[i] + s.y[i]; }
    else if (!(w.geo.V[i] > 0.0)) { what = "volume"; value = w.geo.V[i]; }
    else if (!(w.prim.rho[i] > 0.0) || !std::isfinite(w.prim.rho[i])) { what = "density"; value = w.prim.rho[i]; }
    else if (!std::isfinite(w.prim.u[i]) || !std::isfinite(w.prim.v[i])) { what = "velocity"; value = w.prim.u[i] + w.prim.v[i]; }
    if (what)
      throw InstabilityError(fmt::format("unstable at step {}, t = {:.6g} s: particle {} at ({:.6g}, {:.6g}): {} = {}",
                                         step, t, i, s.x[i], s.y[i], what, value));
  }
}


// The run's state at its first step: the scene's initial particles (at hydrostatic equilibrium
// under gravity), or a checkpoint's state. The hydrostatic datum always comes from the scene's
// initial particles, so a restarted run uses the same one as the run it continues.
RunState start_state(const Scene& scene, const Solids& solids, const RunOptions& opt, PhysicsConfig& cfg) {
  RunState rs;
  rs.s = make_initial_state(scene, solids);
  rs.s.body = initial_body_state(solids);
  GravityParams& gravity = cfg.gravity;
  if (gravity.enabled()) {
    Geometry geo;
    compute_geometry_with_ghosts(rs.s, solids, cfg.mirror, geo);
    std::vector<ExposedArc> real_arcs;  // a ghost's arc mirrors a real one: the datum is the real surface's
    for (const ExposedArc& a : geo.arcs)
      if (a.i < rs.s.size()) real_arcs.push_back(a);
    const double datum = balanced_datum(cfg.eos, gravity.g, rs.s.x, rs.s.y, rs.s.R, real_arcs);
    gravity.hydro = Hydrostatic(cfg.eos, gravity.g, datum);
    if (scene.initial.from.empty()) apply_hydrostatic_density(rs.s, geo, gravity.hydro);  // a lattice starts at rest
  }
  if (!opt.restart.empty()) return read_checkpoint(opt.restart, scene.scene_hash());
  return rs;
}

// The scene's probes; those of a restart continue from its checkpoint, whose history rows must
// hold their columns.
ProbeSet start_probes(const Scene& scene, const PhysicsConfig& cfg, const RunState& rs, const RunOptions& opt) {
  ProbeSet probes(scene, cfg);
  if (opt.restart.empty()) return probes;
  probes.restore(rs.probes, opt.restart.string());
  const std::size_t columns = probes.columns().size();
  for (const HistoryRow& h : rs.history)
    if (h.probe.size() != columns)
      throw CheckpointError(fmt::format("{}: a history row holds {} probe values, the scene's probes {}",
                                        opt.restart.string(), h.probe.size(), columns));
  return probes;
}

// The scene key whose value sets a time-step limit, with that value, for a refusal.
std::string limit_key(const Scene& scene, DtLimiter lim) {
  switch (lim) {
    case DtLimiter::viscous: return fmt::format("key 'fluid.mu' = {}", scene.fluid.mu);
    case DtLimiter::capillary: return fmt::format("key 'fluid.sigma' = {}", scene.fluid.sigma);
    case DtLimiter::gravity: return fmt::format("key 'gravity.g_y' = {}", scene.gravity.g_y);
    case DtLimiter::body:
      return fmt::format("keys 'body.velocity_x', 'body.velocity_y' = ({}, {})", scene.body.velocity_x,
                         scene.body.velocity_y);
    default: return fmt::format("key 'fluid.c0' = {}", scene.fluid.c0);
  }
}

// A fresh start's first stage and time step, computed before the output folder is touched: a
// start that is unstable at once, or whose time step no run could finish with, is refused and
// leaves nothing behind. Returns the first dt.
double preflight(const Scene& scene, const Physics& physics, const RunState& rs) {
  constexpr double min_dt_fraction = 1e-12, max_implied_steps = 1e9;
  Integrator integrator(scene.run.rk_stages);
  StageWork w;
  PhaseTimers timers;
  try {
    integrator.begin_step(rs.s, physics, w, timers);
  } catch (const SolidCrossingError& e) {
    throw SceneError(fmt::format("{}: particle {} at ({:.6g}, {:.6g}) starts on solid {} (signed distance {:.3g} m)",
                                 scene.source, e.particle, e.x.x(), e.x.y(), e.solid, e.distance));
  }
  check_state(rs.s, w, 0, rs.t);
  DtLimiter lim;
  const double dt = physics.stable_dt(rs.s, w, lim), t_end = scene.run.t_end;
  const double steps = std::min(t_end / dt, static_cast<double>(scene.run.max_steps));
  if (!(dt >= min_dt_fraction * t_end) || steps > max_implied_steps)
    throw SceneError(fmt::format("{}: {}: the first time step is {:.3g} s ({} limit), {:.3g} steps to "
                                 "run.t_end = {} s; refused below {:g} x t_end or above {:g} steps",
                                 scene.source, limit_key(scene, lim), dt, to_string(lim), t_end / dt, t_end,
                                 min_dt_fraction, max_implied_steps));
  return dt;
}

// Why the run should stop before the step at hand, if it should.
std::optional<StopKind> stop_request(const RunOptions& opt, long step, double elapsed, double longest_step) {
  if (opt.stop_signal && *opt.stop_signal) return StopKind::signal;
  // Room for this step and for writing the outputs and checkpoint: two of the longest steps.
  if (opt.walltime > 0 && elapsed + 2.0 * longest_step >= opt.walltime) return StopKind::walltime;
  if (step == opt.stop_at_step) return StopKind::at_step;
  return std::nullopt;
}

bool checkpoint_due(const RunOptions& opt, long step, long first_step) {
  return opt.checkpoint_every > 0 && step > first_step && step % opt.checkpoint_every == 0;
}

std::string stop_text(StopKind k, int signal) {
  switch (k) {
    case StopKind::t_end: return "t_end";
    case StopKind::max_steps: return "max_steps";
    case StopKind::walltime: return "walltime";
    case StopKind::at_step: return "stop_at_step";
    case StopKind::probe: return "probe";
    case StopKind::signal: break;
  }
  const char* name = signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : nullptr;
  return name ? fmt::format("signal {}", name) : fmt::format("signal {}", signal);
}

// The output folder, made ready and locked for this run alone: a second run into it would
// interleave its files with this one's. None when the run writes no files. A fresh start then
// removes what a previous run left there and this one may not overwrite (remove_previous_run_files:
// its later snapshots, its checkpoint); a restart keeps them, they are its own run's.
std::unique_ptr<FileLock> claim_output(const RunOptions& opt) {
  if (opt.out_dir.empty()) return nullptr;
  ensure_output_dir(opt.out_dir);
  auto lock = std::make_unique<FileLock>(opt.out_dir / ".fvpm.lock");
  if (!lock->held())
    throw IoError(fmt::format("output folder '{}' is in use: {}; wait for that run or choose another --out",
                                         opt.out_dir.string(), lock->holder_line()));
  if (opt.restart.empty()) remove_previous_run_files(opt.out_dir);
  return lock;
}

// The build's identity, with the thread count this run uses.
RunInfo session_info() {
  RunInfo info = run_info();
  info.threads = omp_get_max_threads();
  return info;
}

// One process's part of a run (its start, or its restart from a checkpoint): what its start sets
// up and its step loop and end share. The members are initialised in declaration order, which is
// the set-up order: a refused restart file (start_state) or a refused start (preflight) stops the
// run before claim_output creates anything.
class Run {
 public:
  Run(const Scene& scene, const RunOptions& opt);
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;
  void step_loop();
  RunResult finish();

 private:
  bool step();
  double begin_step(DtLimiter& lim);
  void record(double dt, DtLimiter lim, bool last);
  HistoryRow history_row(double dt, DtLimiter lim);  // the probes observe it
  void check_mach();
  void capture_due();
  void snapshot_due();
  void conclude(std::optional<StopKind> stop, bool decided);
  void advance(double dt);
  InstabilityError crossed(const SolidCrossingError& e) const;
  ProbeView probe_view() const { return {rs_.s, w_, rs_.t}; }
  Diagnostics diagnostics() const { return diagnose(rs_.s, w_, cfg_, &w_.solids); }  // this stage's solids
  void write_csv_snapshot(const std::string& name, double time);
  void write_snapshot(const std::string& name, double time);
  void write_history();
  void write_outputs();
  void write_summary();
  void checkpoint();
  void fill_result();

  const Scene& scene_;
  const RunOptions& opt_;
  const Clock::time_point t_start_;
  PhysicsConfig cfg_;
  const Solids solids_;
  RunState rs_;  // start_state also sets cfg_.gravity.hydro
  ProbeSet probes_;
  const Physics physics_;
  const double preflight_dt_;                 // 0 for a restart
  const std::unique_ptr<FileLock> out_lock_;  // held for the run's lifetime
  const bool write_;
  Integrator integrator_;
  StageWork w_;
  RunResult res_;
  const RunInfo info_;
  const std::vector<std::string> provenance_;
  const bool has_body_;
  const int body_solid_;  // solid id of the first disc
  std::size_t next_capture_ = 0;
  detail::Progress progress_;
  const double wall_before_;   // wall time of a restarted run before this process (checkpoint)
  double longest_step_ = 0.0;  // [s] wall time, for stopping before the wall-time limit
  bool mach_warned_ = false;   // the Mach warning is given once per process
  double mach_above_since_ = -1.0;  // [s] since when the Mach number is above the bound; < 0: it is not
};

Run::Run(const Scene& scene, const RunOptions& opt)
    : scene_(scene), opt_(opt), t_start_(Clock::now()), cfg_(physics_config(scene)), solids_(scene_solids(scene)),
      rs_(start_state(scene, solids_, opt, cfg_)), probes_(start_probes(scene, cfg_, rs_, opt)),
      physics_(cfg_, solids_),
      preflight_dt_(opt.restart.empty() ? preflight(scene, physics_, rs_) : 0.0), out_lock_(claim_output(opt)), write_(out_lock_ != nullptr),
      integrator_(scene.run.rk_stages), info_(session_info()), provenance_(provenance_lines(info_, scene)),
      has_body_(!solids_.discs.empty()), body_solid_(solids_.disc_solid(0)),
      progress_(opt.quiet || !scene.output.progress, scene.run.t_end), wall_before_(rs_.wall_seconds) {
  if (!rs_.x_built.empty()) {  // a restart: the neighbour build the run had (checkpoint.hpp, NBRS)
    w_.x_built = rs_.x_built;
    w_.y_built = rs_.y_built;
    w_.ghosts = rs_.ghosts;
    w_.n_real = rs_.s.size();
  }
  res_.threads = info_.threads;
  res_.first_step = rs_.step;
  res_.wall_seconds_before = wall_before_;
  // Captures are in memory only: a restarted run keeps those from its restart time on.
  while (next_capture_ < opt.capture_times.size() && opt.capture_times[next_capture_] < rs_.t) ++next_capture_;
  if (write_) write_file_atomic(opt.out_dir / "scene.toml", scene.to_toml());
}

// Steps until the run stops; an instability leaves a last snapshot and the history so far.
void Run::step_loop() {
  try {
    while (step()) {
    }
  } catch (const InstabilityError&) {
    if (write_) {
      progress_.done();
      write_snapshot("unstable.vtp", rs_.t);
      write_history();
    }
    throw;
  }
}

// One step: the stop and checkpoint checks, stage 1 and dt, the outputs of this time, then the
// rest of the step. False at the last step, whose state is recorded and not advanced.
bool Run::step() {
  const auto step_start = Clock::now();
  const double t_end = scene_.run.t_end;
  // Checkpoints are taken here, before stage 1, where the state is exactly the RunState.
  const bool finished = rs_.t >= t_end * (1.0 - 1e-12) || rs_.step >= scene_.run.max_steps;
  const auto stop = finished ? std::nullopt : stop_request(opt_, rs_.step, seconds_since(t_start_), longest_step_);
  if (write_ && !finished && (stop || checkpoint_due(opt_, rs_.step, res_.first_step))) checkpoint();
  DtLimiter lim;
  double dt = begin_step(lim);
  if (rs_.step == 0) probes_.start(probe_view(), diagnostics());
  const bool decided = probes_.decided(probe_view());
  const bool last = finished || stop || decided;
  if (!last && rs_.t + dt > t_end) { dt = t_end - rs_.t; lim = DtLimiter::end_time; }
  record(dt, lim, last);
  if (last) {
    conclude(stop, decided);
    return false;
  }
  advance(dt);
  longest_step_ = std::max(longest_step_, seconds_since(step_start));
  return true;
}

// Stage 1 of the step and the stable dt, with the checks that stop an unstable run.
double Run::begin_step(DtLimiter& lim) {
  try {
    integrator_.begin_step(rs_.s, physics_, w_, res_.timers);
  } catch (const SolidCrossingError& e) {
    throw crossed(e);
  } catch (const InstabilityError& e) {  // the neighbour search met a position the last step made
    throw InstabilityError(fmt::format("unstable at step {}, t = {:.6g} s: {}", rs_.step, rs_.t, e.what()));
  }
  check_state(rs_.s, w_, rs_.step, rs_.t);
  check_mach();
  double dt = physics_.stable_dt(rs_.s, w_, lim);
  if (rs_.step == 0) rs_.dt_first = dt;
  if (!(dt > 1e-6 * rs_.dt_first))
    throw InstabilityError(fmt::format("unstable at step {}, t = {:.6g} s: time step collapsed to {:.3g} s ({} limit)",
                                       rs_.step, rs_.t, dt, to_string(lim)));
  return dt;
}

// The outputs of this time: a history row when due (always at the last step), the captures it
// has reached, and a snapshot when due.
void Run::record(double dt, DtLimiter lim, bool last) {
  if (rs_.step % scene_.output.history_every == 0 || last) {
    rs_.history.push_back(history_row(dt, lim));
    const HistoryRow& h = rs_.history.back();
    progress_.update(rs_.step, rs_.t, dt, lim, probes_.progress(h.probe), h.d.max_speed, h.wall,
                     (rs_.step - res_.first_step) * rs_.s.size());
  }
  capture_due();
  snapshot_due();
}

// Once, when the largest speed has stayed above detail::mach_bound times c0 for two acoustic
// crossings of the fluid, 2 drop.L / c0: one line on stderr, even with --quiet, since it concerns
// the results' validity, not progress. A square start or a release excites an acoustic transient
// whose peak passes the bound for a fraction of a crossing (the square drop's corners reach Mach
// 0.2-0.4 in its first few milliseconds) and is gone after it; a flow that stays above the bound
// longer is outside the weakly compressible model. Checked every step, so a run that leaves the
// model's range briefly and often is still seen.
void Run::check_mach() {
  if (mach_warned_) return;
  const int n = rs_.s.size();  // the real particles
  const double speed2 =
      parallel_max(n, 0.0, [&](int i) { return w_.prim.u[i] * w_.prim.u[i] + w_.prim.v[i] * w_.prim.v[i]; });
  const double mach = std::sqrt(speed2) / cfg_.eos.c0;
  if (!(mach > detail::mach_bound)) {
    mach_above_since_ = -1.0;
    return;
  }
  if (mach_above_since_ < 0.0) mach_above_since_ = rs_.t;
  if (rs_.t - mach_above_since_ < 2.0 * scene_.drop.L / cfg_.eos.c0) return;
  mach_warned_ = true;
  progress_.break_line();
  std::fprintf(stderr, "%s\n", detail::mach_warning(mach, rs_.t, rs_.step, cfg_.eos.c0).c_str());
}

HistoryRow Run::history_row(double dt, DtLimiter lim) {
  const ParticleState& s = rs_.s;
  const double t = rs_.t;
  HistoryRow h;
  h.t = t;
  h.dt = dt;
  h.limiter = lim;
  h.d = diagnostics();
  h.probe = probes_.observe(probe_view(), h.d);
  h.wall = wall_before_ + seconds_since(t_start_);
  if (has_body_) {
    h.body_centre = Vec2(s.body[0], s.body[1]);
    h.body_velocity = Vec2(s.body[2], s.body[3]);
    h.body_force = w_.walls.body_force.empty() ? Vec2(0, 0) : w_.walls.body_force[0];
    // On a symmetry line the solver holds the modelled half's force; report the whole body's.
    if (cfg_.mirror.enabled) h.body_force = Vec2(0.0, 2.0 * h.body_force.y());
    h.body_contacts = solid_contacts(w_.geo, body_solid_, s.size());
  }
  return h;
}

void Run::capture_due() {
  const ParticleState& s = rs_.s;
  const double t = rs_.t;
  while (next_capture_ < opt_.capture_times.size() && t >= opt_.capture_times[next_capture_] * (1.0 - 1e-12)) {
    res_.captures.push_back({t, s.x, s.y, w_.geo.free_surface, s.body, w_.prim.u, w_.prim.v, w_.prim.rho, s.m});
    ++next_capture_;
  }
}

void Run::snapshot_due() {
  const double t = rs_.t, t_end = scene_.run.t_end;
  if (write_ && scene_.output.snapshots > 0 &&
      t >= t_end * rs_.next_snapshot / scene_.output.snapshots * (1.0 - 1e-12)) {
    if (scene_.output.snapshot_format == "csv") write_csv_snapshot(fmt::format("snap_{:05d}.csv", rs_.next_snapshot), t);
    else write_snapshot(fmt::format("snap_{:05d}.vtp", rs_.next_snapshot), t);
    ++rs_.next_snapshot;
  }
}

// How the run ended, at its last step.
void Run::conclude(std::optional<StopKind> stop, bool decided) {
  // Only the time limit ends the probes' watch: a run stopped early (signal, wall time, step,
  // max_steps) leaves what they decide at the end to its restart.
  if (!decided && !stop && rs_.t >= scene_.run.t_end * (1.0 - 1e-12)) probes_.at_end(probe_view());
  res_.stop = stop ? *stop : decided ? StopKind::probe
            : rs_.step >= scene_.run.max_steps ? StopKind::max_steps : StopKind::t_end;
}

// The rest of the step after stage 1, then the clock and the step count.
void Run::advance(double dt) {
  try {
    integrator_.finish_step(rs_.s, dt, physics_, w_, res_.timers);
  } catch (const SolidCrossingError& e) {
    throw crossed(e);
  }
  // A particle that crossed a symmetry line continues as its mirror partner (mirror.hpp).
  if (cfg_.mirror.enabled) fold_across_mirror(rs_.s, cfg_.mirror);
  rs_.t += dt;
  ++rs_.step;
}

// A centre reaching a wall stops the run with the same one-line diagnosis as an instability.
InstabilityError Run::crossed(const SolidCrossingError& e) const {
  return InstabilityError(fmt::format(
      "unstable at step {}, t = {:.6g} s: particle {} at ({:.6g}, {:.6g}): centre reached solid {} "
      "(signed distance {:.3g} m), particles may not cross walls",
      rs_.step, rs_.t, e.particle, e.x.x(), e.x.y(), e.solid, e.distance));
}

// CSV snapshots are for plotting; they are not listed in run.pvd (ParaView reads the .vtp).
void Run::write_csv_snapshot(const std::string& name, double time) {
  const auto t0 = Clock::now();
  write_file_atomic(opt_.out_dir / name, detail::csv_snapshot(rs_.s, w_, solids_, provenance_, time).str());
  res_.timers.output += seconds_since(t0);
}

// A .vtp snapshot: the particles, and for snap_NNNNN.vtp the body and the walls beside it
// (detail::pvd_entries lists them in run.pvd); unstable.vtp holds the particles only.
void Run::write_snapshot(const std::string& name, double time) {
  const auto t0 = Clock::now();
  write_file_atomic(opt_.out_dir / name, detail::snapshot_vtp(rs_.s, w_, rs_.step, time));
  if (name.starts_with("snap_")) {
    if (has_body_)
      write_file_atomic(opt_.out_dir / detail::part_file(name, "body"), detail::body_vtp(rs_.s, solids_, rs_.step, time));
    if (!solids_.walls.empty())
      write_file_atomic(opt_.out_dir / detail::part_file(name, "walls"),
                        detail::walls_vtp(rs_.s, solids_, rs_.step, time));
  }
  rs_.snapshots.emplace_back(time, name);  // once its files are whole
  res_.timers.output += seconds_since(t0);
}

void Run::write_history() {
  const CsvTable t = detail::history_table(rs_.history, provenance_, probes_.columns(), probes_.notes(), has_body_);
  write_file_atomic(opt_.out_dir / "history.csv", t.str());
}

void Run::write_outputs() {
  const auto t0 = Clock::now();
  write_history();
  write_file_atomic(opt_.out_dir / "final.csv", detail::final_table(rs_.s, w_, provenance_).str());
  write_file_atomic(opt_.out_dir / "run.pvd",
                    pvd_collection(detail::pvd_entries(rs_.snapshots, has_body_, !solids_.walls.empty())));
  res_.timers.output += seconds_since(t0);
}

void Run::write_summary() {
  const detail::SummarySource src{scene_, info_, cfg_, rs_.s.size(), !physics_.solids().empty(), rs_.history.back(),
                                  has_body_, opt_.restart};
  write_file_atomic(opt_.out_dir / "summary.json", detail::summary_json(src, res_).dump(2) + "\n");
}

void Run::checkpoint() {
  const auto t0 = Clock::now();
  rs_.wall_seconds = wall_before_ + seconds_since(t_start_);
  rs_.probes = probes_.saved();
  rs_.x_built = w_.x_built;
  rs_.y_built = w_.y_built;
  rs_.ghosts = w_.ghosts;
  res_.checkpoint = opt_.out_dir / "checkpoint.bin";
  write_checkpoint(res_.checkpoint, rs_, scene_.scene_hash());
  res_.timers.output += seconds_since(t0);
}

// The result's summary fields, from the run's last state and history row.
void Run::fill_result() {
  if (res_.stop == StopKind::signal) res_.stop_signal = static_cast<int>(*opt_.stop_signal);
  res_.stop_reason = stop_text(res_.stop, res_.stop_signal);
  if (res_.stop == StopKind::probe) res_.stop_reason = probes_.decision();
  res_.steps = rs_.step;
  res_.t_final = rs_.t;
  res_.final = rs_.history.back().d;
  res_.probe_columns = probes_.column_names();
  res_.probes = probes_.results();
  res_.neighbour_builds = w_.neighbour_builds;
  res_.wall_seconds = seconds_since(t_start_);
  res_.particle_steps_per_second =
      res_.wall_seconds > 0 ? double(rs_.step - res_.first_step) * rs_.s.size() / res_.wall_seconds : 0.0;
}

// The final outputs and the timer table; the run's last state moves into the result.
RunResult Run::finish() {
  progress_.done();
  fill_result();
  if (write_) {
    write_outputs();
    write_summary();
  }
  if (!opt_.quiet) detail::print_timers(res_.timers, res_.wall_seconds);
  res_.history = std::move(rs_.history);
  res_.state = rs_.s;
  res_.geometry = w_.geo;
  res_.prim = w_.prim;
  return std::move(res_);
}

}  // namespace

RunResult run_simulation(const Scene& scene, const RunOptions& opt) {
  if (scene.run.threads > 0) omp_set_num_threads(scene.run.threads);
  Run run(scene, opt);
  run.step_loop();
  return run.finish();
}

}  // namespace fvpm
