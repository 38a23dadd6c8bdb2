// The cost of a scene before it runs (estimate.hpp). The dt is the solver's own: run_simulation
// builds the initial state and computes the first stage and Physics::stable_dt, and stops before
// its first step; nothing here repeats a time-step formula.
#include "fvpm/estimate.hpp"

#include <omp.h>

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "fvpm/parallel.hpp"
#include "fvpm/simulation.hpp"

namespace fvpm {
namespace {

// 22422 -> "22,422"
std::string grouped(long n) {
  std::string d = std::to_string(n < 0 ? -n : n), out;
  for (std::size_t k = 0; k < d.size(); ++k) {
    if (k > 0 && (d.size() - k) % 3 == 0) out += ',';
    out += d[k];
  }
  return n < 0 ? "-" + out : out;
}

std::string duration(double s) {
  if (s < 10.0) return fmt::format("{:.1f} s", s);
  if (s < 120.0) return fmt::format("{:.0f} s", s);
  if (s < 7200.0) return fmt::format("{:.0f} min", s / 60.0);
  return fmt::format("{:.1f} h", s / 3600.0);
}

}  // namespace

RunEstimate estimate_from(int particles, double dt, DtLimiter limiter, double t_end, long max_steps, int threads) {
  RunEstimate e;
  e.particles = particles;
  e.dt = dt;
  e.limiter = limiter;
  e.t_end = t_end;
  // The run loop stops at t >= t_end (1 - 1e-12), its last step cut to end at t_end.
  const double needed = dt > 0 ? std::ceil(t_end / dt * (1.0 - 1e-12)) : HUGE_VAL;
  e.steps_to_t_end = needed < 1e18 ? static_cast<long>(needed) : 1000000000000000000L;
  e.by_max_steps = !(needed <= static_cast<double>(max_steps));
  e.steps = e.by_max_steps ? max_steps : e.steps_to_t_end;
  e.threads_requested = threads > 0 ? threads : 1;
  // Below parallel_min_particles every loop runs serially (parallel.hpp), whatever the thread count.
  e.threads = particles >= parallel_min_particles ? e.threads_requested : 1;
  e.cost_us = e.threads > 1 ? cost_us_two_threads : cost_us_one_thread;
  e.wall_seconds = double(particles) * double(e.steps) * e.cost_us * 1e-6;
  return e;
}

RunEstimate estimate_run(const Scene& scene) {
  RunOptions opt;
  opt.stop_at_step = 0;  // start, stage 1 and stable_dt of step 0, then stop
  opt.quiet = true;      // and no out_dir: nothing is written
  const RunResult r = run_simulation(scene, opt);
  // run_simulation has set the thread count the run would use (run.threads, or OpenMP's default).
  const HistoryRow& h0 = r.history.front();
  return estimate_from(r.state.size(), h0.dt, h0.limiter, scene.run.t_end, scene.run.max_steps,
                       omp_get_max_threads());
}

std::string describe(const RunEstimate& e) {
  const std::string steps =
      e.by_max_steps ? fmt::format("{} steps (run.max_steps; t_end = {:g} s needs {})", grouped(e.steps), e.t_end,
                                   grouped(e.steps_to_t_end))
                     : fmt::format("{} steps to t_end = {:g} s", grouped(e.steps), e.t_end);
  std::string on = fmt::format("on {} thread{}", e.threads, e.threads == 1 ? "" : "s"), why;
  if (e.threads == 1 && e.threads_requested > 1)
    why = fmt::format("fewer than {} particles run serially; ", parallel_min_particles);
  else if (e.threads > 2)
    why = "the 2-thread cost; ";
  return fmt::format("estimate: {} particles, dt = {:.3g} s ({}), {}, ~{} {} ({}{} us per particle-step, "
                     "reference/cost.md section 5)",
                     grouped(e.particles), e.dt, to_string(e.limiter), steps, duration(e.wall_seconds), on, why,
                     e.cost_us);
}

}  // namespace fvpm
