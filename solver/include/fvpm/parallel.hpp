#pragma once
// Below this many particles a loop runs on one thread: the fork/join cost of an OpenMP region
// (microseconds idle, milliseconds on a loaded machine) exceeds the work. Results are the same
// either way: every loop writes only its own particle's entries.
//
// Below the threshold the helpers enter no OpenMP region at all, not even one of a single thread:
// libgomp ends every region with a futex wake of its team, a system call of a few microseconds that
// a small scene would otherwise pay some forty times a step (reference/cost.md 9.9).
#include <algorithm>
#include <limits>
#include <vector>

#include <omp.h>

namespace fvpm {
constexpr int parallel_min_particles = 2048;

// The threads a loop over n particles runs on.
inline int loop_threads(int n) { return n >= parallel_min_particles ? omp_get_max_threads() : 1; }

// f(i) for every i in [0, n), in a static schedule over loop_threads(n) threads.
template <class F>
void parallel_for(int n, F&& f) {
  if (loop_threads(n) == 1) {
    for (int i = 0; i < n; ++i) f(i);
    return;
  }
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) f(i);
}

// body() on every thread of a team of loop_threads(n), or once on the calling thread outside any
// region: its orphaned `omp for`, `barrier` and `single` then run as plain serial code.
template <class F>
void parallel_team(int n, F&& body) {
  const int nthreads = loop_threads(n);
  if (nthreads == 1) {
    body();
    return;
  }
#pragma omp parallel num_threads(nthreads)
  body();
}

// op over init and f(i), i in [0, n): op per thread over a static block, then over the threads in
// order. For an op whose result does not depend on the order of its terms (min, max, and) the result
// is the same for any thread count.
template <class T, class F, class Op>
T parallel_reduce(int n, T init, F f, Op op) {
  std::vector<T> of_thread(loop_threads(n), init);
  parallel_team(n, [&] {
    T m = init;
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) m = op(m, f(i));
    of_thread[omp_get_thread_num()] = m;
  });
  T m = init;
  for (const T& t : of_thread) m = op(m, t);
  return m;
}

// The smallest f(i) over i in [0, n), +inf for n = 0. std::min never takes a NaN (as a serial loop
// would not; an OpenMP min reduction leaves that open).
template <class F>
double parallel_min(int n, F f) {
  return parallel_reduce(n, std::numeric_limits<double>::infinity(), f,
                         [](double a, double b) { return std::min(a, b); });
}

// The largest f(i) over i in [0, n), `floor` for n = 0; a NaN f(i) is never taken.
template <class F>
double parallel_max(int n, double floor, F f) {
  return parallel_reduce(n, floor, f, [](double a, double b) { return std::max(a, b); });
}

// The first i in [0, n) with bad(i), n if there is none.
template <class F>
int parallel_first(int n, F bad) {
  return parallel_reduce(n, n, [&](int i) { return bad(i) ? i : n; }, [](int a, int b) { return std::min(a, b); });
}

}  // namespace fvpm
