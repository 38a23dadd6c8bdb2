#pragma once
// Independent in-memory runs of a case on a few threads (each run serial inside, or one at a time
// with OpenMP inside): results never depend on which thread took a run or when.
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace fvpm::verify {

// The cores the tiers are budgeted for (make test and make verify on 2 cores): a case's in-memory
// runs go to this many workers, one thread each.
constexpr int tier_workers = 2;

// Calls fn(*job) for every job on `workers` threads (at least one), each taking the next job in the
// order given; returns when all are done. The first exception a job throws is rethrown then; no
// job starts after it.
template <class Job, class Fn>
void run_on_workers(const std::vector<Job*>& jobs, int workers, Fn&& fn) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex m;
  auto work = [&] {
    for (std::size_t k; (k = next++) < jobs.size();) {
      try {
        fn(*jobs[k]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!error) error = std::current_exception();
        next = jobs.size();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < std::max(1, workers); ++w) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace fvpm::verify
