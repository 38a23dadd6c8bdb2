// Probes: a [probe.NAME] section enables a measurement that adds its own history columns; unknown
// probes and bad keys are one-line errors; the float/sink watch decides after a restart exactly as
// in a run that never stopped.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "fvpm/probe_body_watch.hpp"
#include "fvpm/probe_rayleigh.hpp"
#include "fvpm/simulation.hpp"
#include "test_files.hpp"
#include "test_runs.hpp"

using namespace fvpm;
using fvpm::test::run_into;
using fvpm::test::TempDir;
namespace fs = std::filesystem;

namespace {

const std::string source = FVPM_SOURCE_DIR;

// The laplace drop, small, with the overrides `sets`; its scene enables the three drop probes.
Scene small_drop(std::vector<std::string> sets) {
  for (const char* s : {"drop.L_over_dx=8", "run.max_steps=3", "output.history_every=1", "output.progress=false"})
    sets.insert(sets.begin(), s);
  return load_scene(source + "/verification/cases/laplace/laplace.toml", sets);
}

// The header row of a history.csv (the first line that is not a '#' line).
std::string header_of(const fs::path& history) {
  std::istringstream in(test::slurp(history));
  std::string line;
  while (std::getline(in, line))
    if (!line.starts_with("#")) return line;
  return "";
}

// The message of the SceneError that parsing `text` raises ("" if none).
std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    parse_scene(text, "scene.toml", sets);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

bool one_line(const std::string& s) { return !s.empty() && s.find('\n') == std::string::npos; }

}  // namespace

TEST_CASE("probes: a [probe.NAME] section adds its columns beside the quantity they scale", "[probe]") {
  const TempDir dir("fvpm_test_probes_columns");
  const std::string generic = "t,dt,dt_limiter,KE,max_speed,Mach_max,R,n_free_surface,centroid_x,centroid_y,"
                              "momentum_x,momentum_y,angular_momentum,mass,K_star,D_moment,V_drift,wall_time";
  const RunResult none = run_into(small_drop({"probe.rayleigh.enabled=false", "probe.capillary_scale.enabled=false",
                                              "probe.laplace_pressure.enabled=false"}),
                                  dir.path / "none");
  CHECK(header_of(dir.path / "none" / "history.csv") == generic);
  CHECK(none.probe_columns.empty());
  CHECK(none.history.back().probe.empty());
  CHECK_THROWS_AS(none.final_value("KE_star"), std::out_of_range);
  CHECK(find_probe<RayleighProbe>(none) == nullptr);

  const RunResult all = run_into(small_drop({}), dir.path / "all");
  CHECK(header_of(dir.path / "all" / "history.csv") ==
        "t,t_star,dt,dt_limiter,KE,KE_star,max_speed,Mach_max,u_star,R,eps_p,p_spread,n_free_surface,centroid_x,"
        "centroid_y,momentum_x,momentum_y,angular_momentum,mass,K_star,D_moment,V_drift,wall_time");
  CHECK(all.probe_columns == std::vector<std::string>{"t_star", "KE_star", "u_star", "eps_p", "p_spread"});
  // The probes measure; they change nothing the generic columns hold.
  REQUIRE(all.history.size() == none.history.size());
  for (std::size_t k = 0; k < all.history.size(); ++k) {
    CHECK(all.history[k].d.KE == none.history[k].d.KE);
    CHECK(all.history[k].probe.size() == 5);
  }
  const HistoryRow& last = all.history.back();
  CHECK(all.value(last, "t_star") == last.t / rayleigh_period(all));
  CHECK(all.final_value("KE_star") == last.d.KE / 4.0);  // sigma P = 1 N/m x 4 L, L = 1 m
  CHECK(rayleigh_period(all) > 0);
  CHECK_THROWS_AS(rayleigh_period(none), std::invalid_argument);
}

TEST_CASE("probes: a section's presence enables its probe; enabled and --set turn it off and on", "[probe][scene]") {
  CHECK_FALSE(parse_scene("", "s.toml").probe.rayleigh.enabled);
  CHECK(parse_scene("[probe.rayleigh]\n", "s.toml").probe.rayleigh.enabled);
  CHECK(parse_scene("probe.rayleigh.enabled = true\n", "s.toml").probe.rayleigh.enabled);
  CHECK_FALSE(parse_scene("[probe.rayleigh]\nenabled = false\n", "s.toml").probe.rayleigh.enabled);
  CHECK(parse_scene("", "s.toml", {"probe.laplace_pressure.enabled=true"}).probe.laplace_pressure.enabled);
  const Scene a = parse_scene("[drop]\non_wall = 0\n[[wall]]\n[probe.contact_angle]\nexclusion = 3\n", "s.toml");
  CHECK(a.probe.contact_angle.enabled);
  CHECK(a.probe.contact_angle.exclusion == 3.0);
  const Scene b = parse_scene(a.to_toml(), "resolved.toml");  // every probe written, on or off
  CHECK(b == a);
  CHECK(b.to_toml().find("[probe.body_watch]\nenabled = false") != std::string::npos);
}

TEST_CASE("probes: an unknown probe, a bad key or a probe the scene cannot carry is one line", "[probe][scene]") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {error_of("[probe.raleigh]\n"), "scene.toml:1: unknown probe '[probe.raleigh]' (known: rayleigh"},
      {error_of("[probe.raleigh]\n"), "did you mean 'rayleigh'?"},
      {error_of("[probe.contact_angle]\nexclusoin = 2\n"), "unknown key 'probe.contact_angle.exclusoin'"},
      {error_of("[drop]\non_wall = 0\n[[wall]]\n[probe.contact_angle]\nexclusion = -1\n"),
       "key 'probe.contact_angle.exclusion' = -1: must be >= 0 [dx]"},
      {error_of("[probe.rayleigh]\nenabled = 1\n"), "key 'probe.rayleigh.enabled' = 1: must be true or false"},
      {error_of("probe = 1\n"), "key 'probe' = 1: must be sections [probe.NAME]"},
      {error_of("[probe]\nrayleigh = true\n"), "key 'probe.rayleigh' = true: must be a section [probe.rayleigh]"},
      {error_of("[probes.rayleigh]\n"), "unknown section 'probes'"},
      {error_of("[probe.contact_angle]\n"), "key 'probe.contact_angle.enabled' = true: needs a drop on a wall"},
      {error_of("[probe.body_watch]\nsink_depth = 1\n"), "key 'probe.body_watch.enabled' = true: needs a dynamic [body]"},
      {error_of("[body]\nradius = 0.2\ndensity = 2\ncentre_y = 2\n[probe.body_watch]\nsink_depth = 1\n"),
       "needs gravity"},
      {error_of("[body]\nradius = 0.2\ndensity = 2\ncentre_y = 2\n[gravity]\ng_y = -1\n[probe.body_watch]\n"),
       "key 'probe.body_watch.sink_depth' = 0: must be > 0 with [probe.body_watch] [m]"},
      {error_of("[body]\nsink_depth = 1\n"), "unknown key 'body.sink_depth' in [body]"},
      {error_of("", {"probe.nothing.enabled=true"}), "--set: unknown section in key 'probe.nothing.enabled'"},
      {error_of("", {"probe.rayleigh.enable=true"}), "--set: unknown key 'probe.rayleigh.enable' in [probe.rayleigh]"},
  };
  for (const auto& [message, expected] : cases) {
    INFO(message);
    CHECK(one_line(message));
    CHECK(message.find(expected) != std::string::npos);
  }
}

TEST_CASE("probes: the body watch decides after a restart as in a run that never stopped", "[probe][checkpoint]") {
  // A body inside the bath, its top 0.05 m short of the sink depth and falling: it sinks at step
  // 74, after the restart at step 40.
  const Scene scene = load_scene(source + "/verification/cases/vella_impact/vella_impact.toml",
                                 {"drop.L=1.6", "drop.L_over_dx=16", "drop.height=0.8", "wall.1.point_x=-0.8",
                                  "wall.2.point_x=0.8", "body.centre_y=0.45", "body.velocity_y=-2",
                                  "probe.body_watch.sink_depth=0.2", "output.history_every=7", "output.progress=false"});
  const TempDir dir("fvpm_test_probes_restart");
  const RunResult whole = run_into(scene, dir.path / "whole");
  const RunResult first = run_into(scene, dir.path / "first", 40);
  REQUIRE(first.stop == StopKind::at_step);
  CHECK(body_outcome(first) == "open");
  const RunResult second = run_into(scene, dir.path / "second", -1, dir.path / "first" / "checkpoint.bin");
  REQUIRE(whole.stop == StopKind::probe);
  REQUIRE(whole.stop_reason == "body sinks");
  CHECK(whole.steps > 40);
  CHECK(second.stop_reason == whole.stop_reason);
  CHECK(second.steps == whole.steps);
  const BodyWatch& a = require_probe<BodyWatchProbe>(whole, "[probe.body_watch]").watch();
  const BodyWatch& b = require_probe<BodyWatchProbe>(second, "[probe.body_watch]").watch();
  CHECK(b.t_decided() == a.t_decided());
  CHECK(b.max_depth() == a.max_depth());
  CHECK(b.evidence() == a.evidence());
  CHECK(test::slurp(dir.path / "whole" / "final.csv") == test::slurp(dir.path / "second" / "final.csv"));
}
