// What one OpenMP region costs (reference/cost.md 9.11): parallel_for over 10^4 doubles, one
// multiply each, on 1 and 2 threads. On one thread the loop is the whole time; on two the
// difference from half of it is the region's start and end, which a step pays some forty times.
#include <benchmark/benchmark.h>

#include <vector>

#include "fvpm/parallel.hpp"
#include "thread_count.hpp"

namespace {

// Args: threads.
void BM_ParallelRegion(benchmark::State& state) {
  const fvpm::bench::ThreadCount threads(static_cast<int>(state.range(0)));
  const int n = 10000;
  std::vector<double> a(n, 1.0);
  for (auto _ : state) {
    fvpm::parallel_for(n, [&](int i) { a[i] *= 1.0000001; });
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(a.data());
}

}  // namespace

BENCHMARK(BM_ParallelRegion)->ArgNames({"threads"})->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();
