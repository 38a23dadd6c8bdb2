#pragma once
// Times whole SSP-RK2 steps of a drop lattice at rest: the loop BM_Step and BM_StepOrder share.
// Warm-up steps leave the initial transient's first steps and fill every capacity, so the timed
// steps allocate nothing. Counters: the particle count and particle-steps per second.
#include <benchmark/benchmark.h>

#include "fvpm/integrator.hpp"
#include "fvpm/setup.hpp"

namespace fvpm::bench {

inline void time_drop_steps(benchmark::State& state, ParticleState s, const PhysicsConfig& cfg) {
  Physics ph(cfg, Solids{});
  initialise_at_rest(s, Solids{}, 1.0);
  Integrator integ(2);
  StageWork w;
  PhaseTimers t;
  auto step = [&] {
    integ.begin_step(s, ph, w, t);
    DtLimiter lim;
    integ.finish_step(s, ph.stable_dt(s, w, lim), ph, w, t);
  };
  for (int k = 0; k < 5; ++k) step();
  for (auto _ : state) step();
  state.counters["particles"] = s.size();
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(s.size()), benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace fvpm::bench
