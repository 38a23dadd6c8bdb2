#pragma once
// Below this many particles a loop runs on one thread: the fork/join cost of an OpenMP region
// (microseconds idle, milliseconds on a loaded machine) exceeds the work. Results are the same
// either way: every loop writes only its own particle's entries.
#include <algorithm>
#include <limits>
#include <vector>

#include <omp.h>

namespace fvpm {
constexpr int parallel_min_particles = 2048;

// The smallest f(i) over i in [0, n), +inf for n = 0: std::min per thread over a static block,
// then over the threads in order. std::min never takes a NaN (as a serial loop would not; an
// OpenMP min reduction leaves that open), and a minimum does not depend on the order of its
// terms, so the result is the same for any thread count.
template <class F>
double parallel_min(int n, F f) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const int nthreads = n >= parallel_min_particles ? omp_get_max_threads() : 1;
  std::vector<double> of_thread(nthreads, inf);
#pragma omp parallel num_threads(nthreads) if (nthreads > 1)
  {
    double m = inf;
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) m = std::min(m, f(i));
    of_thread[omp_get_thread_num()] = m;
  }
  double m = inf;
  for (double t : of_thread) m = std::min(m, t);
  return m;
}

}  // namespace fvpm
