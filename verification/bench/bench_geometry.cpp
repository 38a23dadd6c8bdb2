// Geometry sweep cost (docs/method.md 3.7): build_neighbours + compute_geometry, and compute_geometry
// alone, on a jittered square lattice filling a square, N = 1e3 .. 1e6, R/dx = 1.0 and 1.5,
// 1 and 2 OpenMP threads. Arguments: {N, 10 R/dx, threads}. Counters: ns_per_particle (wall
// time per particle per call), neighbours_per_particle, and the accuracy the run reached
// (closure_residual = max_i |sum_j beta_ij + sum_b beta_ib + E_i| / R_i).
//   fvpm_bench --benchmark_filter=Geometry --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <vector>

#include "fvpm/geometry.hpp"
#include "fvpm/neighbours.hpp"
#include "thread_count.hpp"

namespace {

struct Cloud {
  std::vector<double> x, y, R;
};

// n x n square lattice of spacing dx = 0.01 m, each point moved uniformly within a disc of radius
// 0.4 dx (fixed seed, explicit arithmetic: the same cloud on every platform).
const Cloud& lattice(int N, int Rdx10) {
  static std::map<std::pair<int, int>, Cloud> cache;
  auto& c = cache[{N, Rdx10}];
  if (!c.x.empty()) return c;
  const double dx = 0.01;
  const int n = static_cast<int>(std::lround(std::sqrt(static_cast<double>(N))));
  std::mt19937_64 rng(12345);
  auto u = [&] { return 2.0 * (static_cast<double>(rng() >> 11) * 0x1.0p-53) - 1.0; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      double a, b;
      do { a = u(); b = u(); } while (a * a + b * b >= 1.0);
      c.x.push_back((i + 0.4 * a) * dx);
      c.y.push_back((j + 0.4 * b) * dx);
      c.R.push_back(0.1 * Rdx10 * dx);
    }
  return c;
}

double closure(const Cloud& c, const fvpm::NeighbourList& nb, const fvpm::Geometry& g) {
  double r = 0;
  for (int i = 0; i < nb.size(); ++i) {
    fvpm::Vec2 s = g.E[i];
    for (int q = nb.offset[i]; q < nb.offset[i + 1]; ++q) s += g.beta[q];
    for (int f = g.solid_face_offset[i]; f < g.solid_face_offset[i + 1]; ++f) s += g.solid_faces[f].beta;
    r = std::max(r, s.norm() / c.R[i]);
  }
  return r;
}

void counters(benchmark::State& st, const Cloud& c, const fvpm::NeighbourList& nb, const fvpm::Geometry& g) {
  const double n = static_cast<double>(c.x.size());
  // rate inverted: seconds / (n * 1e-9 * iterations) = nanoseconds per particle
  st.counters["ns_per_particle"] =
      benchmark::Counter(n * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  st.counters["neighbours_per_particle"] = nb.offset.back() / n;
  st.counters["N"] = n;
  st.counters["closure_residual"] = closure(c, nb, g);
}

// One untimed pass: the first allocates every array and sorts every circle's events from scratch
// (Geometry::sweep_rank is not yet a guess). At N = 1e6, or 1e5 on one thread, a repetition is only
// one or two iterations, and that first pass doubled the time it reported.
void warm_up(const Cloud& c, fvpm::NeighbourList& nb, fvpm::Geometry& g) {
  fvpm::build_neighbours(c.x, c.y, c.R, nb);
  fvpm::compute_geometry(c.x, c.y, c.R, fvpm::Solids{}, nb, g);
}

void BM_GeometryWithNeighbours(benchmark::State& st) {
  const Cloud& c = lattice(static_cast<int>(st.range(0)), static_cast<int>(st.range(1)));
  const fvpm::bench::ThreadCount threads(static_cast<int>(st.range(2)));
  fvpm::NeighbourList nb;
  fvpm::Geometry g;
  const fvpm::Solids none;
  warm_up(c, nb, g);
  for (auto _ : st) {
    fvpm::build_neighbours(c.x, c.y, c.R, nb);
    fvpm::compute_geometry(c.x, c.y, c.R, none, nb, g);
    benchmark::DoNotOptimize(g.V.data());
    benchmark::ClobberMemory();
  }
  counters(st, c, nb, g);
}

void BM_GeometryOnly(benchmark::State& st) {
  const Cloud& c = lattice(static_cast<int>(st.range(0)), static_cast<int>(st.range(1)));
  const fvpm::bench::ThreadCount threads(static_cast<int>(st.range(2)));
  fvpm::NeighbourList nb;
  fvpm::Geometry g;
  const fvpm::Solids none;
  warm_up(c, nb, g);
  for (auto _ : st) {
    fvpm::compute_geometry(c.x, c.y, c.R, none, nb, g);
    benchmark::DoNotOptimize(g.V.data());
    benchmark::ClobberMemory();
  }
  counters(st, c, nb, g);
}

void sizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"N", "Rdx10", "threads"});
  b->ArgsProduct({{1000, 10000, 100000, 1000000}, {10, 15}, {1, 2}});
  b->UseRealTime();
  b->Unit(benchmark::kMillisecond);
}

}  // namespace

BENCHMARK(BM_GeometryWithNeighbours)->Apply(sizes);
BENCHMARK(BM_GeometryOnly)->Apply(sizes);
// main(): verification/bench/main.cpp (BENCHMARK_MAIN)
