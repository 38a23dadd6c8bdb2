// The regime tier's stored references (reference/vella_impact_regime.csv and _runs.csv): each
// bracket is what its runs say (the largest F that floats, the smallest that sinks, both ends
// present), narrower than the bisection's width, and the runs are monotone in F: the numbers the
// regime gates compare a new tier with are consistent with the runs they come from, and pass the
// regime gates that need no new run, the one-sided bath-size gate among them.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <utility>

#include <toml++/toml.h>

#include "harness/bisection.hpp"
#include "harness/table.hpp"
#include "harness/vella_model.hpp"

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
  REQUIRE(brackets.size() == 7);
  for (const Record& b : brackets) {
    INFO(b.at("bisection"));
    const Seen& s = seen.at(b.at("bisection"));
    const double lo = std::stod(b.at("lo")), hi = std::stod(b.at("hi"));
    CHECK(s.lo == lo);
    CHECK(s.hi == hi);
    CHECK(s.runs == std::stoi(b.at("runs")));
    CHECK((hi - lo) <= 0.02 * 0.5 * (lo + hi) * (1 + 1e-9));  // the bisection's width
    CHECK(lo < hi);  // monotone: no float above a sink
  }
}

namespace {
// A regime gate's threshold, from studies/regime/gates.toml.
double regime_threshold(const std::string& gate) {
  const toml::table t = toml::parse_file(FVPM_SOURCE_DIR "/studies/regime/gates.toml");
  const auto v = t["gate"][gate]["threshold"].value<double>();
  REQUIRE(v);
  return *v;
}
}  // namespace

TEST_CASE("regime references: the stored brackets pass the one-sided regime gates", "[reference]") {
  const double theta = 100.0 * std::numbers::pi / 180.0;
  const auto brackets = read_csv_records(reference_dir / "vella_impact_regime.csv");
  double previous = INFINITY, lo_8 = NAN, hi_8 = NAN;
  std::map<std::string, std::pair<double, double>> bracket;
  for (const Record& b : brackets) bracket[b.at("bisection")] = {std::stod(b.at("lo")), std::stod(b.at("hi"))};
  for (const Record& b : brackets) {
    if (b.at("bisection").rfind("bisect_R0.03_W", 0) != 0) continue;
    const std::string W = b.at("W");
    INFO("W = " << W);
    const double lo = std::stod(b.at("lo")), hi = std::stod(b.at("hi"));
    // Fc_above_model_R0.03_W*: the bracket's lower end over the quasi-static model.
    CHECK(lo / critical_froude_fixed_angle(std::stod(W), 0.03, theta) >= regime_threshold("Fc_above_model_R0.03_W" + W));
    // boundary_decreasing_in_W (the file lists the weights in increasing order).
    CHECK(0.5 * (lo + hi) < previous);
    previous = 0.5 * (lo + hi);
    if (W == "0.36") lo_8 = lo, hi_8 = hi;
  }
  // Fc_resolution_change_R0.03_W0.36: the 2r/dx = 16 runs bracket F_c, within 2% of the 2r/dx = 8 bracket.
  double lo_16 = -INFINITY, hi_16 = INFINITY;
  for (const Record& r : read_csv_records(reference_dir / "vella_impact_regime_runs.csv")) {
    if (r.at("two_r_over_dx") != "16" || r.at("R") != "0.03") continue;
    const double F = std::stod(r.at("F"));
    if (r.at("outcome") == "floats") lo_16 = std::max(lo_16, F);
    if (r.at("outcome") == "sinks") hi_16 = std::min(hi_16, F);
  }
  REQUIRE(std::isfinite(lo_16));
  REQUIRE(std::isfinite(hi_16));
  CHECK(boundary_move(lo_8, hi_8, lo_16, hi_16).at_most <= regime_threshold("Fc_resolution_change_R0.03_W0.36"));
}

// The bath-size gates on the stored runs: at R = 0.03 and W = 0.6 and 1 (2r/dx = 8) each bath's
// runs are monotone in F, and every larger bath floats at an F where a smaller one sinks, so F_c
// rises with the bath: at W = 1 through 4 x 2.5, 6 x 3.5 and 9 x 4.9, at W = 0.6 from 4 x 2.5 to
// 6 x 3.5 (studies/regime/README.md "Bath size"). The 6 x 3.5 bath then floats at the base
// bracket's upper end, and bath_Fc_fall_R0.03_W*, the largest fall 1 - lo_big / hi the runs allow,
// is at most 0.
TEST_CASE("regime references: the stored runs show F_c at W = 0.6 and 1 rising with the bath", "[reference]") {
  struct Ends {
    double lo = -INFINITY, hi = INFINITY;
  };
  const std::map<std::string, std::size_t> baths{{"0.6", 2}, {"1", 3}};
  std::map<std::string, std::map<double, Ends>> by_width;  // per weight
  for (const Record& r : read_csv_records(reference_dir / "vella_impact_regime_runs.csv")) {
    if (r.at("R") != "0.03" || !baths.count(r.at("W")) || r.at("two_r_over_dx") != "8") continue;
    Ends& e = by_width[r.at("W")][std::stod(r.at("bath_width"))];
    const double F = std::stod(r.at("F"));
    if (r.at("outcome") == "floats") e.lo = std::max(e.lo, F);
    if (r.at("outcome") == "sinks") e.hi = std::min(e.hi, F);
  }
  std::map<std::string, std::pair<double, double>> bracket;
  for (const Record& b : read_csv_records(reference_dir / "vella_impact_regime.csv"))
    bracket[b.at("bisection")] = {std::stod(b.at("lo")), std::stod(b.at("hi"))};
  for (const auto& [W, count] : baths) {
    INFO("W = " << W);
    const auto& widths = by_width[W];
    REQUIRE(widths.size() == count);
    const Ends* smaller = nullptr;
    for (const auto& [width, e] : widths) {
      INFO("bath width " << width);
      CHECK(std::isfinite(e.lo));
      CHECK(e.lo < e.hi);  // monotone in F within each bath
      if (smaller) CHECK(e.lo >= smaller->hi);  // it floats where the smaller bath sinks
      smaller = &e;
    }
    const Ends& base = widths.at(4.0);
    const Ends& big = widths.at(6.0);
    CHECK(1.0 - big.lo / base.hi <= 0.0);
    CHECK(1.0 - big.lo / base.hi <= regime_threshold("bath_Fc_fall_R0.03_W" + W));
    CHECK(bracket.at("bisect_R0.03_W" + W).second == base.hi);  // the stored base bracket is these runs'
  }
  CHECK(bracket.at("bath_x1.5_R0.03_W1").first == by_width["1"].at(6.0).lo);
}
