// The square drop to rest: the time one core needs before the drop's kinetic energy stays below a
// floor for good, the work-precision measure of the laplace case (reference/cost.md, "The square
// drop to rest").
//   BM_DropToRest: args L/dx, 10 c0 [m/s], the mirror lines (0: the whole drop; 2: the quarter
//                  x > x_c, y > y_c, which needs an even L/dx: an odd lattice has a row and a column
//                  on the lines) and 100 CFL. The scene is verification/cases/laplace/laplace.toml
//                  at Oh = 0.0166, run to t* = 20 on 1 thread.
// Counters: the wall seconds at which KE* falls below 1e-10 and 1e-12 for good (from the
// history's rows, every 20 steps), KE* and eps_p at t* = 20, the steps and particles. The timed
// iteration is the whole run.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "fvpm/scene.hpp"
#include "fvpm/simulation.hpp"

using namespace fvpm;

namespace {

// Rayleigh period [s] of the drop (rho = sigma = L = 1) as [probe.rayleigh] finds it, t / t_star
constexpr double tau = 1.14419;

// Wall seconds of the first history row after which KE* stays <= floor; -1 if it never does.
double wall_below_for_good(const RunResult& r, double floor) {
  double wall = -1;
  for (const HistoryRow& h : r.history) {
    if (r.value(h, "KE_star") > floor)
      wall = -1;
    else if (wall < 0)
      wall = h.wall;
  }
  return wall;
}

Scene drop_scene(int L_over_dx, double c0, int mirror_lines, double cfl) {
  std::vector<std::string> set = {"drop.L_over_dx=" + std::to_string(L_over_dx), "fluid.c0=" + std::to_string(c0),
                                  "run.cfl=" + std::to_string(cfl),
                                  "ausm.M_inf=" + std::to_string(0.5 / c0), "run.threads=1",
                                  "run.t_end=" + std::to_string(20.0 * tau)};
  if (mirror_lines == 2)
    for (const char* s : {"symmetry.enabled=true", "symmetry.horizontal=true"}) set.emplace_back(s);
  return load_scene(FVPM_SOURCE_DIR "/verification/cases/laplace/laplace.toml", set);
}

void BM_DropToRest(benchmark::State& state) {
  const Scene scene = drop_scene(static_cast<int>(state.range(0)), 0.1 * static_cast<double>(state.range(1)),
                                 static_cast<int>(state.range(2)), 0.01 * static_cast<double>(state.range(3)));
  RunOptions opt;
  opt.quiet = true;
  RunResult r;
  for (auto _ : state) {
    r = run_simulation(scene, opt);
    state.SetIterationTime(r.wall_seconds);
  }
  const HistoryRow& end = r.history.back();
  state.counters["s_to_KE_1e-10"] = wall_below_for_good(r, 1e-10);
  state.counters["s_to_KE_1e-12"] = wall_below_for_good(r, 1e-12);
  state.counters["KE_star_end"] = r.value(end, "KE_star");
  state.counters["t_star_end"] = r.value(end, "t_star");
  state.counters["eps_p_end"] = r.value(end, "eps_p");
  state.counters["steps"] = static_cast<double>(r.steps);
  state.counters["particles"] = r.state.size();
}

}  // namespace

// The laplace case's drop (L/dx = 25, c0 = 10, CFL 0.45); the quarter of the nearest even lattice
// at the case's settings, at CFL 0.4, 0.5 and 0.6 (0.6: the drop is held off rest), and at c0 = 5.
// Three repetitions whatever --benchmark_repetitions says: a repetition of all six takes ~3 min.
BENCHMARK(BM_DropToRest)
    ->ArgNames({"L_over_dx", "c0x10", "mirrors", "cflx100"})
    ->Args({25, 100, 0, 45})
    ->Args({26, 100, 2, 45})
    ->Args({26, 100, 2, 40})
    ->Args({26, 100, 2, 50})
    ->Args({26, 100, 2, 60})
    ->Args({26, 50, 2, 40})
    ->Unit(benchmark::kSecond)
    ->UseManualTime()
    ->Iterations(1)
    ->Repetitions(3);
