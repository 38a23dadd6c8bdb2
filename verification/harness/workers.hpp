#pragma once
// Independent jobs on a limited number of workers. The cases use it for independent simulation runs
// (each serial inside, or a separate process), so results never depend on which worker took a job
// or when.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace fvpm::verify {

// A limit on how many jobs run at once, shared by callers that do not know of each other: the
// impact case's independent bisections each submit their rounds, and at most two solver processes
// (the machine's two cores) run at any time, so a core left idle by one bisection's short run goes
// to another's. When a slot frees, the waiting job with the highest priority (an estimated cost)
// starts, ties in the order they were ticketed: so a batch's longest-first order holds, and a chain
// of long runs (one bisection's rounds, each waiting for the last) is not queued behind rounds of
// short ones, which would leave one core idle at its end. No caller starves: the callers submit a
// finite number of jobs.
class Slots {
 public:
  explicit Slots(int slots) : free_(slots) {}
  Slots(const Slots&) = delete;
  Slots& operator=(const Slots&) = delete;

  std::uint64_t ticket(double priority = 0.0) {
    std::lock_guard<std::mutex> lock(m_);
    if (unsettled_caller_ == this) settle_locked();
    waiting_.emplace(-priority, next_ticket_);
    return next_ticket_++;
  }
  // Blocks until `ticket` is the first waiting one, a slot is free and every expected caller has
  // asked for one or finished, then takes the slot.
  void acquire(std::uint64_t ticket) {
    std::unique_lock<std::mutex> lock(m_);
    cv_.wait(lock, [&] { return unsettled_ == 0 && free_ > 0 && waiting_.begin()->second == ticket; });
    --free_;
    waiting_.erase(waiting_.begin());
    cv_.notify_all();
  }
  void release() {
    {
      std::lock_guard<std::mutex> lock(m_);
      ++free_;
    }
    cv_.notify_all();
  }

  // Callers that run side by side (run_concurrently): no job starts while one of them is between
  // batches (has none waiting or running, and has not returned), so a free slot goes to the
  // costliest job of all of theirs, not to the caller that asked first: at the start, a resumed
  // bisection with fewer finished runs to read back; after a round, any other bisection's waiting
  // round, ahead of the next round of the one that has just finished. The wait is the callers'
  // own work between batches (milliseconds). A caller thread announces itself with `arrive`
  // before its work and `leave` after it.
  void expect_callers(int n) {
    std::lock_guard<std::mutex> lock(m_);
    unsettled_ += n;
  }
  void arrive() {
    caller_of_ = this;
    unsettled_caller_ = this;
  }
  void leave() {
    if (caller_of_ == this) caller_of_ = nullptr;
    if (unsettled_caller_ != this) return;
    std::lock_guard<std::mutex> lock(m_);
    settle_locked();
  }
  // Whether this thread is one of the expected callers.
  bool is_caller() const { return caller_of_ == this; }
  // The last job of a caller's batch: its slot frees and, in the same step, the caller is between
  // batches again (it marks itself with `between_batches` once it has joined the batch).
  void release_last_of_caller() {
    {
      std::lock_guard<std::mutex> lock(m_);
      ++free_;
      ++unsettled_;
    }
    cv_.notify_all();
  }
  void between_batches() { unsettled_caller_ = this; }

 private:
  void settle_locked() {
    unsettled_caller_ = nullptr;
    --unsettled_;
    cv_.notify_all();
  }

  std::mutex m_;
  std::condition_variable cv_;
  int free_;
  int unsettled_ = 0;  // expected callers between batches (none waiting or running) and not returned
  std::uint64_t next_ticket_ = 0;
  std::set<std::pair<double, std::uint64_t>> waiting_;  // (-priority, ticket): the first starts next
  static inline thread_local Slots* caller_of_ = nullptr;         // this thread is an expected caller
  static inline thread_local Slots* unsettled_caller_ = nullptr;  // ... and between batches
};

// Runs every job in its own thread, each holding one of `slots` while it runs; returns when all are
// done. The jobs are ticketed here, in the order given and with priority(job), before any starts.
template <class Job, class Fn, class Priority>
void run_on_slots(const std::vector<Job*>& jobs, Slots& slots, Fn&& fn, Priority&& priority) {
  if (jobs.empty()) return;
  const bool caller = slots.is_caller();
  std::vector<std::uint64_t> tickets;
  for (Job* job : jobs) tickets.push_back(slots.ticket(priority(*job)));
  std::atomic<std::size_t> left{jobs.size()};
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < jobs.size(); ++k)
    threads.emplace_back([&slots, &fn, &left, caller, job = jobs[k], t = tickets[k]] {
      slots.acquire(t);
      fn(*job);
      if (--left == 0 && caller)
        slots.release_last_of_caller();
      else
        slots.release();
    });
  for (auto& t : threads) t.join();
  if (caller) slots.between_batches();
}

// The same, every job at the same priority: they start in the order given.
template <class Job, class Fn>
void run_on_slots(const std::vector<Job*>& jobs, Slots& slots, Fn&& fn) {
  run_on_slots(jobs, slots, fn, [](const Job&) { return 0.0; });
}

// Runs `jobs` at most `workers` at a time, starting them in the order given.
template <class Job, class Fn>
void run_on_workers(const std::vector<Job*>& jobs, int workers, Fn&& fn) {
  Slots slots(workers);
  run_on_slots(jobs, slots, fn);
}

// Marks a caller thread of Slots::expect_callers for its lifetime.
class SlotCaller {
 public:
  explicit SlotCaller(Slots* slots) : slots_(slots) {
    if (slots_) slots_->arrive();
  }
  ~SlotCaller() {
    if (slots_) slots_->leave();
  }
  SlotCaller(const SlotCaller&) = delete;
  SlotCaller& operator=(const SlotCaller&) = delete;

 private:
  Slots* slots_;
};

// Runs each task in its own thread and waits for all (tasks that share Slots for their heavy work).
// With `slots`, no job of theirs starts while a task is between batches (Slots::expect_callers), so
// the costliest waiting job starts first.
inline void run_concurrently(const std::vector<std::function<void()>>& tasks, Slots* slots = nullptr) {
  if (slots) slots->expect_callers(static_cast<int>(tasks.size()));
  std::vector<std::thread> threads;
  for (const auto& task : tasks)
    threads.emplace_back([slots, &task] {
      const SlotCaller caller(slots);
      task();
    });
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
