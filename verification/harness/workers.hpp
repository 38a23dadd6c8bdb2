#pragma once
// Independent jobs on a limited number of workers. The cases use it for independent simulation runs
// (each serial inside, or a separate process), so results never depend on which worker took a job
// or when.
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace fvpm::verify {

// A limit on how many jobs run at once, shared by callers that do not know of each other: the
// impact case's independent bisections each submit their rounds, and at most two solver processes
// (the machine's two cores) run at any time, so a core left idle by one bisection's short run goes
// to another's. Jobs start in the order they were ticketed (first come, first served), which keeps
// a batch's longest-first order and lets no caller starve.
class Slots {
 public:
  explicit Slots(int slots) : free_(slots) {}
  Slots(const Slots&) = delete;
  Slots& operator=(const Slots&) = delete;

  std::uint64_t ticket() {
    std::lock_guard<std::mutex> lock(m_);
    return next_ticket_++;
  }
  // Blocks until `ticket` is the oldest waiting one and a slot is free, then takes the slot.
  void acquire(std::uint64_t ticket) {
    std::unique_lock<std::mutex> lock(m_);
    cv_.wait(lock, [&] { return serving_ == ticket && free_ > 0; });
    --free_;
    ++serving_;
    cv_.notify_all();
  }
  void release() {
    {
      std::lock_guard<std::mutex> lock(m_);
      ++free_;
    }
    cv_.notify_all();
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  int free_;
  std::uint64_t next_ticket_ = 0, serving_ = 0;
};

// Runs every job in its own thread, each holding one of `slots` while it runs; returns when all are
// done. The jobs are ticketed here, in the order given, before any starts.
template <class Job, class Fn>
void run_on_slots(const std::vector<Job*>& jobs, Slots& slots, Fn&& fn) {
  std::vector<std::thread> threads;
  for (Job* job : jobs) {
    const std::uint64_t t = slots.ticket();
    threads.emplace_back([&slots, &fn, job, t] {
      slots.acquire(t);
      fn(*job);
      slots.release();
    });
  }
  for (auto& t : threads) t.join();
}

// Runs `jobs` at most `workers` at a time, starting them in the order given.
template <class Job, class Fn>
void run_on_workers(const std::vector<Job*>& jobs, int workers, Fn&& fn) {
  Slots slots(workers);
  run_on_slots(jobs, slots, fn);
}

// Runs each task in its own thread and waits for all (tasks that share Slots for their heavy work).
inline void run_concurrently(const std::vector<std::function<void()>>& tasks) {
  std::vector<std::thread> threads;
  for (const auto& task : tasks) threads.emplace_back(task);
  for (auto& t : threads) t.join();
}

// A job of a known set, with an estimated cost and at most one prerequisite.
struct CostedJob {
  std::string name;
  double cost = 0;  // estimated seconds: among the jobs that may start, the most costly starts first
  int after = -1;   // index of the job that must finish first; -1: none
  std::function<void()> run;
};

// Runs a known set of jobs on `workers` threads (at least one): whenever a worker is free it takes,
// among the jobs whose prerequisite is done, the most costly, so the long jobs of a batch do not
// finish last. The first exception a job throws is rethrown once every worker has stopped; no job
// starts after it.
void run_costed_jobs(std::vector<CostedJob>& jobs, int workers);

}  // namespace fvpm::verify
