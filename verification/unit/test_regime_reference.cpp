// The regime tier's stored references (reference/vella_impact_regime.csv and _runs.csv): each
// bracket is what its runs say (the largest F that floats, the smallest that sinks, both ends
// present), narrower than the bisection's width, and the runs are monotone in F: the numbers the
// regime gates compare a new tier with are consistent with the runs they come from.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <string>

#include "harness/table.hpp"

using namespace fvpm::verify;

namespace {
const std::filesystem::path reference_dir = FVPM_SOURCE_DIR "/reference";

// The bisection a run belongs to: its tag up to _F<F>; the R = 0.03, W = 0.36 bisection starts from
// the full tier's pair.
std::string bisection_of(const std::string& tag) {
  if (tag == "paper_float_R0.03" || tag == "paper_sink_R0.03") return "bisect_R0.03_W0.36";
  const auto f = tag.rfind("_F");
  return f == std::string::npos ? std::string() : tag.substr(0, f);
}
}  // namespace

TEST_CASE("regime references: each stored bracket is what its stored runs say", "[reference]") {
  struct Seen {
    double lo = -INFINITY, hi = INFINITY;
    int runs = 0;
  };
  std::map<std::string, Seen> seen;
  for (const Record& r : read_csv_records(reference_dir / "vella_impact_regime_runs.csv")) {
    Seen& s = seen[bisection_of(r.at("tag"))];
    const double F = std::stod(r.at("F"));
    if (r.at("outcome") == "floats") s.lo = std::max(s.lo, F);
    if (r.at("outcome") == "sinks") s.hi = std::min(s.hi, F);
    ++s.runs;
  }
  const auto brackets = read_csv_records(reference_dir / "vella_impact_regime.csv");
  REQUIRE(brackets.size() == 8);
  for (const Record& b : brackets) {
    INFO(b.at("bisection"));
    const Seen& s = seen.at(b.at("bisection"));
    const double lo = std::stod(b.at("lo")), hi = std::stod(b.at("hi"));
    CHECK(s.lo == lo);
    CHECK(s.hi == hi);
    CHECK(s.runs == std::stoi(b.at("runs")));
    const double width = b.at("bisection").rfind("bath_x", 0) == 0 ? 0.01 : 0.02;  // BisectOptions width
    CHECK((hi - lo) <= width * 0.5 * (lo + hi) * (1 + 1e-9));
    CHECK(lo < hi);  // monotone: no float above a sink
  }
}
