// The job limits of verification/harness/workers.hpp: the impact case's bisections run side by
// side and must never start more than two solver processes, nor lose or repeat a run; the Rayleigh
// case's costed jobs start the most costly ready job first and never before its prerequisite.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "harness/workers.hpp"

using namespace fvpm::verify;

namespace {

// Counts the jobs running at once; each job holds its slot for a moment so others overlap it.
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
    std::this_thread::yield();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    --running;
  }
};

}  // namespace

TEST_CASE("Slots: callers that share slots never run more jobs at once than there are slots", "[workers]") {
  Slots slots(2);
  Occupancy occ;
  std::vector<std::vector<int>> batches(6);
  for (int b = 0; b < 6; ++b) batches[b] = {2 * b, 2 * b + 1};
  std::vector<std::function<void()>> callers;
  for (auto& batch : batches)
    callers.push_back([&] {
      std::vector<int*> jobs;
      for (int& id : batch) jobs.push_back(&id);
      for (int round = 0; round < 3; ++round) run_on_slots(jobs, slots, [&](int& id) { occ.run(id); });
    });
  run_concurrently(callers);
  CHECK(occ.most.load() <= 2);
  CHECK(occ.running.load() == 0);
  REQUIRE(occ.started.size() == 36);  // 6 callers x 3 rounds x 2 jobs: none lost, none repeated
  std::vector<int> count(12, 0);
  for (int id : occ.started) ++count[id];
  CHECK(std::all_of(count.begin(), count.end(), [](int c) { return c == 3; }));
}

TEST_CASE("Slots: one slot runs a batch's jobs one at a time in the order given", "[workers]") {
  Slots slots(1);
  Occupancy occ;
  std::vector<int> ids{4, 0, 3, 1, 2};
  std::vector<int*> jobs;
  for (int& id : ids) jobs.push_back(&id);
  run_on_slots(jobs, slots, [&](int& id) { occ.run(id); });
  CHECK(occ.most.load() == 1);
  CHECK(occ.started == ids);
}

TEST_CASE("Slots: the waiting job with the highest priority starts first, ties in the order given", "[workers]") {
  Slots slots(1);
  Occupancy occ;
  std::vector<int> ids{0, 1, 2, 3};
  const std::vector<double> priority{0.0, 5.0, 1.0, 5.0};
  std::vector<int*> jobs;
  for (int& id : ids) jobs.push_back(&id);
  run_on_slots(jobs, slots, [&](int& id) { occ.run(id); }, [&](const int& id) { return priority[id]; });
  CHECK(occ.most.load() == 1);
  CHECK(occ.started == std::vector<int>{1, 3, 2, 0});
}

TEST_CASE("Slots: a costly job ticketed later overtakes a waiting cheap one of another caller", "[workers]") {
  Slots slots(1);
  const std::uint64_t blocker = slots.ticket();
  slots.acquire(blocker);  // the slot is busy while both callers ticket
  const std::uint64_t cheap = slots.ticket(1.0), costly = slots.ticket(100.0);
  std::mutex m;
  std::vector<std::string> started;
  const auto job = [&](std::uint64_t t, const char* name) {
    slots.acquire(t);
    {
      std::lock_guard<std::mutex> lock(m);
      started.push_back(name);
    }
    slots.release();
  };
  std::thread a(job, cheap, "cheap"), b(job, costly, "costly");
  slots.release();
  a.join();
  b.join();
  CHECK(started == std::vector<std::string>{"costly", "cheap"});
}

TEST_CASE("Slots: callers started side by side start no job before each has asked or returned", "[workers]") {
  Slots slots(1);
  std::mutex m;
  std::vector<std::string> started;
  const auto submit = [&](const char* name, double priority) {
    std::vector<std::string> job{name};
    std::vector<std::string*> jobs{&job[0]};
    run_on_slots(jobs, slots, [&](std::string& n) {
      std::lock_guard<std::mutex> lock(m);
      started.push_back(n);
    }, [&](const std::string&) { return priority; });
  };
  // The cheap caller asks at once, the costly one after a while (a bisection with more finished
  // runs to read back), and a third returns without asking.
  run_concurrently({[&] { submit("cheap", 1.0); },
                    [&] {
                      std::this_thread::sleep_for(std::chrono::milliseconds(50));
                      submit("costly", 100.0);
                    },
                    [] {}},
                   &slots);
  CHECK(started == std::vector<std::string>{"costly", "cheap"});
}

TEST_CASE("Slots: a caller between rounds keeps its place ahead of cheaper waiting jobs", "[workers]") {
  Slots slots(1);
  std::mutex m;
  std::vector<std::string> started;
  const auto submit = [&](std::string name, double priority) {
    std::vector<std::string*> jobs{&name};
    run_on_slots(jobs, slots, [&](std::string& n) {
      std::lock_guard<std::mutex> lock(m);
      started.push_back(n);
    }, [&](const std::string&) { return priority; });
  };
  // A bisection of costly rounds, which works out its next round after each (the sleep), beside a
  // cheap one whose run waits all the while.
  run_concurrently({[&] {
                      submit("costly round 1", 100.0);
                      std::this_thread::sleep_for(std::chrono::milliseconds(50));
                      submit("costly round 2", 100.0);
                    },
                    [&] { submit("cheap", 1.0); }},
                   &slots);
  CHECK(started == std::vector<std::string>{"costly round 1", "costly round 2", "cheap"});
}

TEST_CASE("Slots: as many slots as jobs lets them all run", "[workers]") {
  Slots slots(3);
  Occupancy occ;
  std::vector<int> ids{0, 1, 2};
  std::vector<int*> jobs;
  for (int& id : ids) jobs.push_back(&id);
  run_on_slots(jobs, slots, [&](int& id) { occ.run(id); });
  CHECK(occ.started.size() == 3);
  CHECK(occ.most.load() >= 1);
  CHECK(occ.most.load() <= 3);
}

TEST_CASE("run_on_workers: a fixed number of workers, every job once, in the order given", "[workers]") {
  Occupancy occ;
  std::vector<int> ids{5, 4, 3, 2, 1, 0};
  std::vector<int*> jobs;
  for (int& id : ids) jobs.push_back(&id);
  run_on_workers(jobs, 1, [&](int& id) { occ.run(id); });
  CHECK(occ.started == ids);
  run_on_workers(jobs, 2, [&](int& id) { occ.run(id); });
  CHECK(occ.most.load() <= 2);
  CHECK(occ.started.size() == 12);
}

namespace {

// Jobs that record when they start and end, in one sequence.
struct Trace {
  std::mutex m;
  std::vector<std::string> events;
  void add(const std::string& e) {
    std::lock_guard<std::mutex> lock(m);
    events.push_back(e);
  }
  long at(const std::string& e) const {
    return std::find(events.begin(), events.end(), e) - events.begin();
  }
};

CostedJob traced(Trace& trace, const std::string& name, double cost, int after = -1) {
  return {name, cost, after, [&trace, name] {
            trace.add("start " + name);
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            trace.add("end " + name);
          }};
}

}  // namespace

TEST_CASE("run_costed_jobs: one worker starts the most costly ready job first", "[workers]") {
  Trace trace;
  std::vector<CostedJob> jobs{traced(trace, "a", 1), traced(trace, "b", 3), traced(trace, "c", 2)};
  run_costed_jobs(jobs, 1);
  CHECK(trace.events == std::vector<std::string>{"start b", "end b", "start c", "end c", "start a", "end a"});
}

TEST_CASE("run_costed_jobs: a job never starts before its prerequisite has ended", "[workers]") {
  Trace trace;
  // The costly job "late" waits for the cheap "first"; the idle worker meanwhile takes "other".
  std::vector<CostedJob> jobs{traced(trace, "first", 1), traced(trace, "late", 10, 0), traced(trace, "other", 5)};
  run_costed_jobs(jobs, 2);
  REQUIRE(trace.events.size() == 6);
  CHECK(trace.at("start late") > trace.at("end first"));
  CHECK(trace.at("start other") < trace.at("start late"));
  // With one worker the prerequisite runs first although it is the cheapest.
  Trace serial;
  std::vector<CostedJob> chain{traced(serial, "first", 1), traced(serial, "late", 10, 0)};
  run_costed_jobs(chain, 1);
  CHECK(serial.events == std::vector<std::string>{"start first", "end first", "start late", "end late"});
}

TEST_CASE("run_costed_jobs: the first exception is rethrown and no job starts after it", "[workers]") {
  Trace trace;
  std::vector<CostedJob> jobs{traced(trace, "after", 1),
                              {"fails", 5, -1, [] { throw std::runtime_error("job failed"); }},
                              traced(trace, "cheaper", 2)};
  CHECK_THROWS_WITH(run_costed_jobs(jobs, 1), "job failed");
  CHECK(trace.events.empty());
}
