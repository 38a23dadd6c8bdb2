#include "harness/workers.hpp"

#include <algorithm>
#include <exception>

namespace fvpm::verify {

namespace {

enum class JobState { pending, running, done };

// The next job to start: the most costly pending one whose prerequisite is done; -1 if none may
// start now; -2 if none is pending.
int next_job(const std::vector<CostedJob>& jobs, const std::vector<JobState>& state) {
  int pick = -1;
  bool pending = false;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    if (state[k] != JobState::pending) continue;
    pending = true;
    if (jobs[k].after >= 0 && state[jobs[k].after] != JobState::done) continue;
    if (pick < 0 || jobs[k].cost > jobs[pick].cost) pick = static_cast<int>(k);
  }
  return pending ? pick : -2;
}

}  // namespace

void run_costed_jobs(std::vector<CostedJob>& jobs, int workers) {
  std::mutex mu;
  std::condition_variable cv;
  std::vector<JobState> state(jobs.size(), JobState::pending);
  std::exception_ptr error;
  auto worker = [&] {
    for (;;) {
      int pick = -1;
      {
        std::unique_lock<std::mutex> lock(mu);
        cv.wait(lock, [&] { return error || (pick = next_job(jobs, state)) != -1; });
        if (error || pick == -2) return;
        state[pick] = JobState::running;
      }
      try {
        jobs[pick].run();
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
      }
      {
        std::lock_guard<std::mutex> lock(mu);
        state[pick] = JobState::done;
      }
      cv.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < std::max(1, workers); ++w) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace fvpm::verify
