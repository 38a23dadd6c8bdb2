// Whole time steps of the square drop (neighbours, geometry, fluxes, cohesion, SSP-RK2) against
// the number of particles and threads. Counters: particle-steps per second and the particle count.
// Error counters come from the verification runs (speed-vs-error figure of the laplace report).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>

#include "fvpm/integrator.hpp"
#include "fvpm/setup.hpp"

using namespace fvpm;

namespace {

// Args: L/dx (N = (L/dx)^2), threads, viscous (0/1).
void BM_Step(benchmark::State& state) {
  const int n_side = static_cast<int>(state.range(0));
  omp_set_num_threads(static_cast<int>(state.range(1)));
  Scene scene;
  scene.drop.L_over_dx = n_side;
  PhysicsConfig cfg;
  cfg.sigma = 1.0;
  cfg.mu = state.range(2) ? 0.0166 : 0.0;
  Physics ph(cfg, Solids{});
  ParticleState s = make_drop_lattice(scene);
  initialise_at_rest(s, Solids{}, 1.0);
  Integrator integ(2);
  StageWork w;
  PhaseTimers t;
  for (int k = 0; k < 5; ++k) {  // warm up: leave the initial transient's first steps, fill capacities
    integ.begin_step(s, ph, w, t);
    DtLimiter lim;
    integ.finish_step(s, ph.stable_dt(s, w, lim), ph, w, t);
  }
  for (auto _ : state) {
    integ.begin_step(s, ph, w, t);
    DtLimiter lim;
    integ.finish_step(s, ph.stable_dt(s, w, lim), ph, w, t);
  }
  state.counters["particles"] = s.size();
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(s.size()), benchmark::Counter::kIsIterationInvariantRate);
  omp_set_num_threads(2);
}

}  // namespace

BENCHMARK(BM_Step)
    ->ArgNames({"L_over_dx", "threads", "viscous"})
    ->ArgsProduct({{25, 50, 100, 316}, {1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
