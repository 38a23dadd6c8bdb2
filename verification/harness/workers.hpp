#pragma once
// Runs independent jobs on a few worker threads, taking them in order from a shared queue. The
// cases use it for independent simulation runs (each serial inside, or a separate process), so
// results never depend on which worker took a job.
#include <cstddef>
#include <mutex>
#include <thread>
#include <vector>

namespace fvpm::verify {

template <class Job, class Fn>
void run_on_workers(const std::vector<Job*>& jobs, int workers, Fn&& fn) {
  std::mutex m;
  std::size_t next = 0;
  auto worker = [&] {
    for (;;) {
      Job* job;
      {
        std::lock_guard<std::mutex> lock(m);
        if (next >= jobs.size()) return;
        job = jobs[next++];
      }
      fn(*job);
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < workers; ++k) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

}  // namespace fvpm::verify
