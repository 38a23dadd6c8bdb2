#pragma once
// What a scene will cost before it runs (`fvpm check`): the first step's stable dt and the limit
// that sets it, the step count to run.t_end (at most run.max_steps), and a wall time from a
// measured cost per particle-step.
#include <string>

#include "fvpm/physics.hpp"
#include "fvpm/scene.hpp"

namespace fvpm {

// Measured cost of a whole SSP-RK2 step of the square drop, R/dx = 1, inviscid, at N = 99 856:
// 2.56 us per particle-step on 1 thread and 1.41 us on 2 threads (reference/cost.md section 5,
// `make bench` on a quiet 2-core machine). The viscous step costs ~10% more, R/dx = 1.5 2.5-3.3x
// and a graded bath 1.5-2x (same file, sections 5 and 6): the estimate is a guide, not a bound.
inline constexpr double cost_us_one_thread = 2.6;
inline constexpr double cost_us_two_threads = 1.4;

struct RunEstimate {
  int particles = 0;
  double dt = 0;  // [s] stable dt of the first step
  DtLimiter limiter = DtLimiter::acoustic;
  double t_end = 0;            // [s]
  long steps = 0;              // steps to t_end at dt, at most max_steps
  bool by_max_steps = false;   // steps is run.max_steps, short of t_end
  long steps_to_t_end = 0;     // at dt, whatever max_steps (at most 1e18)
  int threads_requested = 1;   // run.threads, or the OpenMP default when it is 0
  int threads = 1;             // the loops' threads: 1 below parallel_min_particles (parallel.hpp)
  double cost_us = 0;          // [us] per particle-step
  double wall_seconds = 0;     // [s] particles x steps x cost
};

// The step count and wall time of a run whose dt stays at `dt` (the run's dt follows the flow).
// `threads`: what the run would ask OpenMP for (>= 1).
RunEstimate estimate_from(int particles, double dt, DtLimiter limiter, double t_end, long max_steps, int threads);

// The scene's initial state and first stage, built by the solver itself: run_simulation stopped
// at step 0, in memory, quiet (its start, stage 1 and stable_dt, then no step). Then
// estimate_from. Throws what run_simulation throws at its start (SceneError for a start inside a
// solid or an absurd time step, IoError, InstabilityError, ...). Sets the OpenMP thread count as
// the run would.
RunEstimate estimate_run(const Scene& scene);

// One line, e.g. for verification/cases/laplace/laplace.toml: "estimate: 625 particles, dt = 0.000476 s
// (acoustic), 21,012 steps to t_end = 10 s, ~34 s on 1 thread (2.6 us per particle-step,
// reference/cost.md section 5)".
std::string describe(const RunEstimate& e);

}  // namespace fvpm
