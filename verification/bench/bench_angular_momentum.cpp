// Cost of the angular momentum work of one step (angular_momentum.hpp) against the whole step,
// on the jittered square drop (L/dx = 25 and 100, Oh = 0.0166, 1 thread):
//   BM_AngularMomentumStep: two stages' internal-force copies, regions and torque removal, and
//                           the step balance: what Physics::rates and Integrator add to a step;
//   BM_JitteredStep:        the whole SSP-RK2 step of the same drop, which includes that work.
// The share is the ratio of the two medians (reference/cost.md, "Angular momentum").
#include <benchmark/benchmark.h>

#include "fvpm/angular_momentum.hpp"
#include "fvpm/integrator.hpp"
#include "fvpm/setup.hpp"
#include "thread_count.hpp"

using namespace fvpm;

namespace {

struct JitteredDrop {
  Physics ph;
  ParticleState s;
  Integrator integ{2};
  StageWork w;
  PhaseTimers t;
  Rates r;
  explicit JitteredDrop(int n_side) : ph(config(), Solids{}) {
    Scene scene;
    scene.drop.L_over_dx = n_side;
    scene.drop.jitter = 0.2;
    s = make_drop_lattice(scene);
    initialise_at_rest(s, Solids{}, 1.0);
    for (int k = 0; k < 20; ++k) step();  // past the first steps; every capacity filled
    ph.prepare(s, w, t);
    ph.rates(s, w, r, t);
  }
  static PhysicsConfig config() {
    PhysicsConfig cfg;
    cfg.surface_tension.sigma = 1.0;
    cfg.viscous.mu = 0.0166;
    return cfg;
  }
  void step() {
    integ.begin_step(s, ph, w, t);
    DtLimiter lim;
    integ.finish_step(s, ph.stable_dt(s, w, lim), ph, w, t);
  }
};

// Arg: L/dx.
void BM_AngularMomentumStep(benchmark::State& state) {
  const fvpm::bench::ThreadCount one_thread(1);
  JitteredDrop d(static_cast<int>(state.range(0)));
  const int n = d.s.size();
  Regions g;
  RegionMoments mom = d.w.angular_momentum.region_moments;
  StepTorque torque;
  std::vector<double> fx, fy, px(n), py(n);
  for (auto _ : state) {
    torque.begin(d.w.angular_momentum.regions, mom, d.s.x, d.s.y, d.s.px, d.s.py);
    for (int stage = 0; stage < 2; ++stage) {
      fx = d.r.px;  // Physics::rates: the rates before the interparticle terms, then the difference
      fy = d.r.py;
      for (int i = 0; i < n; ++i) {
        fx[i] = d.r.px[i] - fx[i];
        fy[i] = d.r.py[i] - fy[i];
        fx[i] += d.w.surface_tension.fx[i];  // cohesion
        fy[i] += d.w.surface_tension.fy[i];
      }
      find_regions(d.s.x, d.s.y, d.s.R, d.w.nbr, n, g);
      px = d.r.px;
      py = d.r.py;
      remove_internal_torque(g, d.s.x, d.s.y, d.s.m, fx, fy, nullptr, px, py, mom);
      torque.add_stage(0.5, d.s.x, d.s.y, d.s.px, d.s.py, d.r.x, d.r.y, px, py);
    }
    torque.finish(1e-6, d.s.x, d.s.y, d.s.m, px, py);
    benchmark::DoNotOptimize(px.data());
  }
  state.counters["particles"] = n;
}

void BM_JitteredStep(benchmark::State& state) {
  const fvpm::bench::ThreadCount one_thread(1);
  JitteredDrop d(static_cast<int>(state.range(0)));
  for (auto _ : state) d.step();
  state.counters["particles"] = d.s.size();
}

}  // namespace

// The px, py copies stand in for the rates the removal updates in place: two O(N) copies per
// stage that the solver does not make, so the share is an upper bound.
BENCHMARK(BM_AngularMomentumStep)->ArgNames({"L_over_dx"})->Arg(25)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_JitteredStep)->ArgNames({"L_over_dx"})->Arg(25)->Arg(100)->Unit(benchmark::kMicrosecond);
