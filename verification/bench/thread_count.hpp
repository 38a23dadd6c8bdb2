#pragma once
// The OpenMP thread count for one benchmark, restored when it ends (the next benchmark then starts
// from the process's own count, whatever OMP_NUM_THREADS set).
#include <omp.h>

namespace fvpm::bench {

class ThreadCount {
 public:
  explicit ThreadCount(int n) { omp_set_num_threads(n); }
  ~ThreadCount() { omp_set_num_threads(saved_); }
  ThreadCount(const ThreadCount&) = delete;
  ThreadCount& operator=(const ThreadCount&) = delete;

 private:
  int saved_ = omp_get_max_threads();
};

}  // namespace fvpm::bench
