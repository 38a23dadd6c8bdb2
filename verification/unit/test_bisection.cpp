// The critical-F bisection driver (verification/harness/bisection.hpp) on synthetic boundaries, so
// its bracketing is checked in seconds rather than only inside the many-hour regime tier.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "harness/bisection.hpp"

using namespace fvpm::verify;

namespace {

// A boundary at Fc: floats below, sinks at and above. A trial costs 10 + F seconds; every batch
// asked for is kept.
struct Synthetic {
  explicit Synthetic(double boundary) : Fc(boundary) {}
  double Fc;
  std::vector<std::vector<double>> batches;
  RunTrials runner() {
    return [this](const std::vector<double>& F) {
      batches.push_back(F);
      std::vector<Trial> out;
      for (double f : F) out.push_back({f, f < Fc ? "floats" : "sinks", 10.0 + f});
      return out;
    };
  }
};

void require_valid_bracket(const BisectResult& b, double Fc, double width) {
  REQUIRE(b.found());
  CHECK(b.lo < Fc);
  CHECK(b.hi >= Fc);
  CHECK(b.hi - b.lo <= width * b.Fc());
}

}  // namespace

TEST_CASE("bisection: runs the ends, then thirds until the bracket is 2% wide", "[bisection]") {
  Synthetic s{3.3};
  const BisectResult b = bisect_critical(s.runner(), 3.0, 3.6);
  require_valid_bracket(b, 3.3, 0.02);
  REQUIRE(s.batches.size() >= 2);
  CHECK(s.batches[0] == std::vector<double>{3.0, 3.6});
  for (std::size_t k = 1; k < s.batches.size(); ++k) CHECK(s.batches[k].size() == 2);
  // 18% wide: thirds give 6%, 2%, 0.67%: three rounds after the ends.
  CHECK(s.batches.size() == 4);
  CHECK(b.trials.size() == 8);
  // Each batch costs its longest trial; one progress row per valid bracket, the last the result.
  double wall = 0;
  for (const auto& batch : s.batches) wall += 10.0 + batch.back();
  CHECK(b.wall == Approx(wall));
  REQUIRE(b.progress.size() == s.batches.size());
  CHECK(b.progress.back()[0] == Approx(wall));
  CHECK(b.progress.back()[1] == b.lo);
  CHECK(b.progress.back()[2] == b.hi);
  for (std::size_t k = 1; k < b.progress.size(); ++k)
    CHECK(b.progress[k][2] - b.progress[k][1] < b.progress[k - 1][2] - b.progress[k - 1][1]);
}

TEST_CASE("bisection: given ends that bracket are the start and are not run again", "[bisection]") {
  Synthetic s{3.2};
  const std::vector<Trial> ends{{3.075, "floats", 100.0}, {3.342, "sinks", 80.0}};
  const BisectResult b = bisect_critical(s.runner(), 1.0, 9.0, {}, ends);
  require_valid_bracket(b, 3.2, 0.02);
  for (const auto& batch : s.batches)
    for (double f : batch) CHECK((f > 3.075 && f < 3.342));
  CHECK(b.trials.front().F == 3.075);
  CHECK(b.progress.front()[0] == 100.0);  // the pair ran side by side: the longer of the two
  // Ends that do not bracket (both float) are ignored: the bisection runs its own.
  Synthetic t{3.5};
  const std::vector<Trial> wrong{{3.075, "floats", 1.0}, {3.342, "floats", 1.0}};
  const BisectResult c = bisect_critical(t.runner(), 3.0, 4.0, {}, wrong);
  require_valid_bracket(c, 3.5, 0.02);
  CHECK(t.batches.front() == std::vector<double>{3.0, 4.0});
}

TEST_CASE("bisection: an end on the wrong side becomes the other end", "[bisection]") {
  SECTION("sinks at lo: the boundary is below it") {
    Synthetic s{2.0};
    const BisectResult b = bisect_critical(s.runner(), 2.5, 3.0);
    require_valid_bracket(b, 2.0, 0.02);
    REQUIRE(s.batches.size() >= 2);
    CHECK(s.batches[1] == std::vector<double>{2.5 / 1.5});  // only the moved end runs
    CHECK(b.progress.front()[1] == Approx(2.5 / 1.5));
    CHECK(b.progress.front()[2] == 2.5);
  }
  SECTION("floats at hi: the boundary is above it, capped at F_max") {
    Synthetic s{11.0};
    BisectOptions opt;
    opt.F_max = 12.0;
    const BisectResult b = bisect_critical(s.runner(), 5.0, 6.0, opt);
    require_valid_bracket(b, 11.0, 0.02);
    CHECK(s.batches[1] == std::vector<double>{9.0});
    CHECK(s.batches[2] == std::vector<double>{12.0});
  }
}

TEST_CASE("bisection: no boundary is reported as NaN, not as a bracket", "[bisection]") {
  SECTION("floats at F_max") {
    Synthetic s{20.0};
    const BisectResult b = bisect_critical(s.runner(), 8.0, 11.0);
    CHECK_FALSE(b.found());
    CHECK(std::isnan(b.lo));
    CHECK(s.batches.back() == std::vector<double>{12.0});
  }
  SECTION("not bracketed after the allowed moves") {
    Synthetic s{0.1};
    BisectOptions opt;
    opt.max_expansions = 2;
    const BisectResult b = bisect_critical(s.runner(), 3.0, 4.0, opt);
    CHECK_FALSE(b.found());
    CHECK(s.batches.size() == 3);
  }
  SECTION("an undecided or failed trial") {
    for (const char* bad : {"open", "error"}) {
      int calls = 0;
      const RunTrials run = [&](const std::vector<double>& F) {
        std::vector<Trial> out;
        for (double f : F) out.push_back({f, ++calls == 4 ? bad : (f < 3.3 ? "floats" : "sinks"), 1.0});
        return out;
      };
      const BisectResult b = bisect_critical(run, 3.0, 3.6);
      CHECK_FALSE(b.found());
      CHECK(b.trials.size() == 4);  // stopped at the round with the bad trial
    }
  }
  SECTION("outcomes not monotone in F") {
    const RunTrials inverted = [](const std::vector<double>& F) {
      std::vector<Trial> out;
      for (double f : F) out.push_back({f, f < 3.3 ? "sinks" : "floats", 1.0});
      return out;
    };
    CHECK_FALSE(bisect_critical(inverted, 3.0, 3.6).found());
    const RunTrials island = [](const std::vector<double>& F) {  // sinks only in [3.1, 3.3)
      std::vector<Trial> out;
      for (double f : F) out.push_back({f, (f >= 3.1 && f < 3.3) || f >= 3.55 ? "sinks" : "floats", 1.0});
      return out;
    };
    CHECK_FALSE(bisect_critical(island, 3.0, 3.6).found());
  }
  SECTION("an empty start bracket") {
    Synthetic s{3.0};
    CHECK_FALSE(bisect_critical(s.runner(), 4.0, 4.0).found());
    CHECK(s.batches.empty());
  }
}

TEST_CASE("boundary move: the largest and smallest change two brackets allow", "[bisection]") {
  const BoundaryMove inside = boundary_move(1.0, 1.02, 1.005, 1.015);
  CHECK(inside.at_most == Approx(0.015));
  CHECK(inside.at_least == 0.0);
  const BoundaryMove above = boundary_move(1.0, 1.02, 1.05, 1.06);
  CHECK(above.at_most == Approx(0.06));
  CHECK(above.at_least == Approx(1.05 / 1.02 - 1.0));
  CHECK(std::isinf(boundary_move(1.0, 1.02, 1.02, INFINITY).at_most));
}
