// The in-memory runs of a case on a few threads (verification/harness/workers.hpp): every job once,
// never more at once than there are workers, and a job's exception rethrown with no job after it.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "harness/workers.hpp"

using namespace fvpm::verify;

namespace {

// Counts the jobs running at once. Each job holds its worker until `overlap` jobs have been seen
// running together (or 2 s have passed), so the count does not hang on how the threads happen to
// be scheduled on a loaded machine, and a serial executor fails the check instead of hanging.
struct Occupancy {
  std::atomic<int> running{0}, most{0};
  std::mutex m;
  std::vector<int> started;
  int overlap = 1;
  void run(int id) {
    const int now = ++running;
    int seen = most.load();
    while (now > seen && !most.compare_exchange_weak(seen, now)) {
    }
    {
      std::lock_guard<std::mutex> lock(m);
      started.push_back(id);
    }
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (most.load() < overlap && std::chrono::steady_clock::now() < give_up)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    --running;
  }
};

}  // namespace

TEST_CASE("run_on_workers: a fixed number of workers, every job once, in the order given", "[workers]") {
  Occupancy occ;
  std::vector<int> ids{5, 4, 3, 2, 1, 0};
  std::vector<int*> jobs;
  for (int& id : ids) jobs.push_back(&id);
  run_on_workers(jobs, 1, [&](int& id) { occ.run(id); });
  CHECK(occ.started == ids);
  occ.overlap = 2;
  run_on_workers(jobs, 2, [&](int& id) { occ.run(id); });
  CHECK(occ.most.load() == 2);
  CHECK(occ.started.size() == 12);
}

TEST_CASE("run_on_workers: the first exception is rethrown and no job starts after it", "[workers]") {
  std::vector<int> ids{0, 1, 2};
  std::vector<int*> jobs;
  for (int& id : ids) jobs.push_back(&id);
  std::vector<int> ran;
  CHECK_THROWS_WITH(run_on_workers(jobs, 1,
                                   [&](int& id) {
                                     ran.push_back(id);
                                     if (id == 1) throw std::runtime_error("job failed");
                                   }),
                    "job failed");
  CHECK(ran == std::vector<int>{0, 1});
}
