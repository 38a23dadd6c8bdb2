// Whole time steps of the square drop (neighbours, geometry, fluxes, cohesion, SSP-RK2).
//   BM_Step:      against the number of particles (N = 625 .. 1e6), threads, viscosity, R/dx;
//   BM_StepTerms: one optional physics term at a time at N = 1e4, 1 thread, so each term's cost
//                 is the difference from the bare step (a disabled term is never called).
// Counters: particle-steps per second and the particle count. Error counters come from the
// verification runs (speed-vs-error figures of the reports).
#include <benchmark/benchmark.h>

#include <cmath>

#include "drop_steps.hpp"
#include "fvpm/setup.hpp"
#include "thread_count.hpp"

using namespace fvpm;

namespace {

enum Term { bare = 0, cohesion = 1, viscous = 2, gravity = 3, all_terms = 4 };

PhysicsConfig config_with(Term t) {
  PhysicsConfig cfg;
  const bool all = t == all_terms;
  cfg.surface_tension.sigma = (all || t == cohesion) ? 1.0 : 0.0;
  cfg.viscous.mu = (all || t == viscous) ? 0.0166 : 0.0;
  if (all || t == gravity) cfg.gravity.g = Vec2(0.0, -1.0);
  return cfg;
}

// Times steps of a drop with L/dx = n_side (drop_steps.hpp).
void time_steps(benchmark::State& state, int n_side, double R_over_dx, const PhysicsConfig& cfg) {
  Scene scene;
  scene.drop.L_over_dx = n_side;
  scene.kernel.R_over_dx = R_over_dx;
  fvpm::bench::time_drop_steps(state, make_drop_lattice(scene), cfg);
}

// Args: L/dx (N = (L/dx)^2), threads, viscous (0/1), 10 R/dx.
void BM_Step(benchmark::State& state) {
  const fvpm::bench::ThreadCount threads(static_cast<int>(state.range(1)));
  PhysicsConfig cfg = config_with(state.range(2) ? viscous : bare);
  cfg.surface_tension.sigma = 1.0;
  time_steps(state, static_cast<int>(state.range(0)), 0.1 * static_cast<double>(state.range(3)), cfg);
}

// Args: term (Term), at L/dx = 100, R/dx = 1, 1 thread.
void BM_StepTerms(benchmark::State& state) {
  const fvpm::bench::ThreadCount one_thread(1);
  time_steps(state, 100, 1.0, config_with(static_cast<Term>(state.range(0))));
}

}  // namespace

BENCHMARK(BM_Step)
    ->ArgNames({"L_over_dx", "threads", "viscous", "Rdx10"})
    ->ArgsProduct({{25, 50, 100, 316, 1000}, {1, 2}, {0, 1}, {10}})
    ->ArgsProduct({{100, 316}, {1, 2}, {0}, {15}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK(BM_StepTerms)
    ->ArgNames({"term"})
    ->DenseRange(bare, all_terms)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
