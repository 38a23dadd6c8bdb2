// The cost estimate of `fvpm check` (fvpm/estimate.hpp): its dt and limiter are those of the
// solver's own first step, and its step count, threads and wall time follow from them.
#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>
#include <vector>

#include "fvpm/estimate.hpp"
#include "fvpm/parallel.hpp"
#include "fvpm/simulation.hpp"
#include "test_runs.hpp"

using namespace fvpm;

namespace {

Scene laplace(std::vector<std::string> sets) {
  sets.insert(sets.begin(), "output.progress=false");
  return load_scene(std::string(FVPM_SOURCE_DIR) + "/verification/cases/laplace/laplace.toml", sets);
}

// The first history row of a real one-step run: the dt and limiter the estimate must reproduce.
HistoryRow first_row(Scene s) {
  s.run.max_steps = 1;
  return run_simulation(s, test::quiet_in_memory()).history.front();
}

}  // namespace

TEST_CASE("estimate: steps to t_end, capped by max_steps", "[estimate]") {
  const RunEstimate a = estimate_from(100, 0.3, DtLimiter::acoustic, 1.0, 1000, 1);
  CHECK(a.steps == 4);  // 0.3 + 0.3 + 0.3 + a last step cut to 0.1
  CHECK(a.steps_to_t_end == 4);
  CHECK_FALSE(a.by_max_steps);
  // A dt that divides t_end: no extra step for the round-off of t_end / dt.
  CHECK(estimate_from(100, 0.1, DtLimiter::acoustic, 1.0, 1000, 1).steps == 10);
  CHECK(estimate_from(100, 0.25, DtLimiter::acoustic, 1.0, 1000, 1).steps == 4);

  const RunEstimate b = estimate_from(100, 1e-3, DtLimiter::viscous, 10.0, 30, 1);
  CHECK(b.steps == 30);
  CHECK(b.by_max_steps);
  CHECK(b.steps_to_t_end == 10000);
  CHECK(b.limiter == DtLimiter::viscous);
  // A dt far below t_end does not overflow the step count.
  const RunEstimate c = estimate_from(100, 1e-300, DtLimiter::acoustic, 10.0, 50, 1);
  CHECK(c.steps == 50);
  CHECK(c.steps_to_t_end > 0);
}

TEST_CASE("estimate: threads and wall time from the measured cost per particle-step", "[estimate]") {
  // Below parallel_min_particles every loop is serial: the 1-thread cost, whatever is asked for.
  const RunEstimate small = estimate_from(parallel_min_particles - 1, 0.01, DtLimiter::acoustic, 1.0, 1000, 2);
  CHECK(small.threads == 1);
  CHECK(small.threads_requested == 2);
  CHECK(small.cost_us == cost_us_one_thread);
  CHECK(small.wall_seconds == Approx((parallel_min_particles - 1) * 100 * cost_us_one_thread * 1e-6));

  const RunEstimate two = estimate_from(10000, 0.01, DtLimiter::acoustic, 1.0, 1000, 2);
  CHECK(two.threads == 2);
  CHECK(two.cost_us == cost_us_two_threads);
  CHECK(two.wall_seconds == Approx(10000 * 100 * cost_us_two_threads * 1e-6));
  CHECK(estimate_from(10000, 0.01, DtLimiter::acoustic, 1.0, 1000, 1).cost_us == cost_us_one_thread);
  CHECK(estimate_from(10000, 0.01, DtLimiter::acoustic, 1.0, 1000, 8).cost_us == cost_us_two_threads);
}

TEST_CASE("estimate: the line names particles, dt, limiter, steps, wall time and the cost's source", "[estimate]") {
  const std::string a = describe(estimate_from(625, 4.5e-4, DtLimiter::acoustic, 10.0, 100000000, 1));
  CHECK(a == "estimate: 625 particles, dt = 0.00045 s (acoustic), 22,223 steps to t_end = 10 s, ~36 s on 1 thread "
             "(2.6 us per particle-step, reference/cost.md section 5)");
  const std::string b = describe(estimate_from(100000, 1e-4, DtLimiter::capillary, 1.0, 500, 2));
  CHECK(b == "estimate: 100,000 particles, dt = 0.0001 s (capillary), 500 steps (run.max_steps; t_end = 1 s needs "
             "10,000), ~70 s on 2 threads (1.4 us per particle-step, reference/cost.md section 5)");
  CHECK_THAT(describe(estimate_from(625, 1e-3, DtLimiter::viscous, 1.0, 10, 2)),
             Catch::Contains("on 1 thread (fewer than 2048 particles run serially; 2.6 us"));
}

TEST_CASE("estimate: dt and limiter are the solver's first step's", "[estimate]") {
  // The laplace drop at rest (acoustic), made viscous (mu = 10: C_v rho dx^2 / mu is ~0.1 of the
  // acoustic dt) and capillary (sigma = 1000: sqrt(rho dx^3 / (2 pi sigma)) is ~0.3 of it).
  struct Case {
    const char* set;
    DtLimiter limiter;
  };
  for (const Case& c : {Case{"fluid.mu=0.0166", DtLimiter::acoustic}, Case{"fluid.mu=10", DtLimiter::viscous},
                        Case{"fluid.sigma=1000", DtLimiter::capillary}}) {
    INFO(c.set);
    const Scene s = laplace({"drop.L_over_dx=10", c.set});
    const RunEstimate e = estimate_run(s);
    const HistoryRow h = first_row(s);
    CHECK(e.particles == 100);
    CHECK(e.dt == h.dt);  // bit-identical: the same code on the same state
    CHECK(e.limiter == c.limiter);
    CHECK(h.limiter == c.limiter);
    CHECK(e.t_end == s.run.t_end);
    CHECK(e.steps == estimate_from(100, h.dt, h.limiter, s.run.t_end, s.run.max_steps, 1).steps);
  }
}

TEST_CASE("estimate: a start the solver refuses is refused", "[estimate]") {
  // The drop's lattice straddles a wall through its centre.
  Scene s = laplace({"drop.L_over_dx=10"});
  s.walls.push_back(Scene::WallSpec{});  // the line y = 0, fluid above
  CHECK_THROWS_AS(estimate_run(s), fvpm::SceneError);
}
