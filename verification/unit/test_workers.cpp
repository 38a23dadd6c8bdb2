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

// Counts the jobs running at once; each job holds its worker for a moment so others overlap it.
struct Occupancy {
  std::atomic<int> running{0}, most{0};
  std::mutex m;
  std::vector<int> started;
  void run(int id) {
    const int now = ++running;
    int seen = most.load();
    while (now > seen && !most.compare_exchange_weak(seen, now)) {
    }
    {
      std::lock_guard<std::mutex> lock(m);
      started.push_back(id);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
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
