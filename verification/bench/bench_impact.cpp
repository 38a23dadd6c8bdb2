// Time steps of the cylinder-impact scene (verification/harness/impact_scene.hpp, the vella_impact
// case's runs) on uniform and graded baths, the cost behind the case's wall times:
//   BM_ImpactStep: args 1000 R and coarsening levels (0 = uniform bath), 1 thread as in the case
//                  (each run is its own serial process there, two side by side).
// Each iteration runs the scene twice, to `warm` and to `warm + timed` steps, and is timed as the
// difference of the two runs' wall times: the set-up (lattice, hydrostatic start) cancels and the
// timed steps are those just after the first touch, where the body's contact line forms.
// Counters: particle-steps per second and the particle count.
#include <benchmark/benchmark.h>

#include "fvpm/simulation.hpp"
#include "harness/impact_scene.hpp"

using namespace fvpm;

namespace {

constexpr long warm = 20, timed = 200;

RunResult run_steps(Scene scene, long steps) {
  scene.run.max_steps = steps;
  RunOptions opt;
  opt.quiet = true;
  return run_simulation(scene, opt);
}

void BM_ImpactStep(benchmark::State& state) {
  verify::Impact in;
  in.R = 1e-3 * static_cast<double>(state.range(0));
  in.coarsen_levels = static_cast<int>(state.range(1));
  in.F = 3.342;  // the paper's sinking run
  Scene scene = verify::impact_scene(in);
  scene.run.threads = 1;
  int particles = 0;
  double seconds = 0;  // the rate is formed here: which clock a kIsRate counter divides by is not
                       // stated for manual timing
  for (auto _ : state) {
    const RunResult a = run_steps(scene, warm), b = run_steps(scene, warm + timed);
    state.SetIterationTime(b.wall_seconds - a.wall_seconds);
    seconds += b.wall_seconds - a.wall_seconds;
    particles = static_cast<int>(b.state.size());
  }
  state.counters["particles"] = particles;
  state.counters["particle_steps_per_s"] = double(particles) * timed * double(state.iterations()) / seconds;
}

}  // namespace

// R = 0.2 uniform (the full tier's bath, 2,000 particles); R = 0.05 uniform (32,000) against
// 3 levels (4,175: the regime tier's small-R runs); R = 0.03 on 4 levels (7,485: the full
// tier's second paper pair).
BENCHMARK(BM_ImpactStep)
    ->ArgNames({"R1000", "levels"})
    ->Args({200, 0})
    ->Args({50, 0})
    ->Args({50, 3})
    ->Args({30, 4})
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime();
