// Checkpoint/restart: a run stopped and restarted is bit-identical to one that never stopped, and
// damaged or foreign checkpoint files are refused with a one-line message.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <iterator>
#include <string>
#include <vector>

#include "fvpm/checkpoint.hpp"
#include "fvpm/simulation.hpp"
#include "fvpm/output.hpp"
#include "fvpm/probe_body_watch.hpp"
#include "fvpm/setup.hpp"
#include "test_files.hpp"
#include "test_runs.hpp"

using namespace fvpm;
using fvpm::test::run_into;
using fvpm::test::TempDir;
namespace fs = std::filesystem;

namespace {

constexpr long N = 30;  // steps before and after the restart

Scene case_scene(const std::string& file, std::vector<std::string> sets) {
  // History rows every 7 steps: the restart step N is not a row step, nor is 2N (both runs stop at
  // 2N, by stop_at_step or max_steps).
  // The caller's settings come last, so they override these.
  for (const char* s : {"run.max_steps=60", "output.history_every=7", "output.progress=false"})
    sets.insert(sets.begin(), s);
  const std::string name = file.substr(0, file.find('.'));  // laplace.toml: verification/cases/laplace/
  return load_scene(std::string(FVPM_SOURCE_DIR) + "/verification/cases/" + name + "/" + file, sets);
}

void require_same_state(const ParticleState& a, const ParticleState& b) {
  REQUIRE(a.x == b.x);
  REQUIRE(a.y == b.y);
  REQUIRE(a.m == b.m);
  REQUIRE(a.px == b.px);
  REQUIRE(a.py == b.py);
  REQUIRE(a.R == b.R);
  REQUIRE(a.V_evolved == b.V_evolved);
  REQUIRE(a.body == b.body);
}

// Bit for bit: a probe value may be NaN (a contact angle that could not be measured).
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// Everything of a history row except its wall-clock time.
void require_same_history(const std::vector<HistoryRow>& a, const std::vector<HistoryRow>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    INFO("history row " << k);
    REQUIRE(a[k].t == b[k].t);
    REQUIRE(a[k].dt == b[k].dt);
    REQUIRE(a[k].d.KE == b[k].d.KE);
    REQUIRE(a[k].d.centroid == b[k].d.centroid);
    REQUIRE(a[k].body_centre == b[k].body_centre);
    REQUIRE(same_bits(a[k].probe, b[k].probe));
  }
}

// The probes end in the same state, the float/sink watch with the same deepest depth and outcome.
void require_same_probes(const RunResult& a, const RunResult& b) {
  REQUIRE(a.probe_columns == b.probe_columns);
  REQUIRE(a.probes.size() == b.probes.size());
  for (std::size_t k = 0; k < a.probes.size(); ++k) {
    INFO("probe " << a.probes[k]->name());
    REQUIRE(same_bits(a.probes[k]->saved(), b.probes[k]->saved()));
  }
  CHECK(body_outcome(a) == body_outcome(b));
}

void require_restart_identical(const std::string& name, const Scene& scene, long N = ::N) {
  const TempDir dir("fvpm_test_checkpoint_" + name);
  const RunResult whole = run_into(scene, dir.path / "whole", 2 * N);
  const RunResult first = run_into(scene, dir.path / "first", N);
  REQUIRE(first.stop == StopKind::at_step);
  REQUIRE(first.steps == N);
  const RunResult second = run_into(scene, dir.path / "second", 2 * N, dir.path / "first" / "checkpoint.bin");
  REQUIRE(whole.steps == 2 * N);
  REQUIRE(second.first_step == N);
  REQUIRE(second.steps == 2 * N);
  REQUIRE(second.t_final == whole.t_final);
  // The Verlet list is reused over several steps, so the restart (which builds it afresh at step
  // N) builds it from other positions than the continuous run: the numbers must not notice.
  CHECK(whole.neighbour_builds < whole.steps);
  require_same_state(whole.state, second.state);
  require_same_history(whole.history, second.history);
  require_same_probes(whole, second);
  CHECK(test::slurp(dir.path / "whole" / "final.csv") == test::slurp(dir.path / "second" / "final.csv"));
}

// A small RunState with every block non-empty.
RunState sample_state() {
  Scene scene;
  scene.drop.L_over_dx = 4;
  RunState rs;
  rs.s = make_drop_lattice(scene);
  initialise_at_rest(rs.s, Solids{}, 1.0);
  rs.step = 12;
  rs.t = 0.125;
  rs.history.resize(2);
  rs.history[1].probe = {0.25, std::numeric_limits<double>::quiet_NaN()};
  rs.history[1].limiter = DtLimiter::capillary;
  rs.probes = {{"rayleigh", {2.5}}, {"body_watch", {-0.125}}};
  rs.snapshots = {{0.0, "snap_00000.vtp"}, {0.1, "snap_00001.vtp"}};
  return rs;
}

// The blocks of a checkpoint image (layout in checkpoint.hpp), to build altered files from.
std::vector<std::string> split_blocks(const std::string& bytes) {
  std::vector<std::string> out;
  for (std::size_t at = 20; at < bytes.size() - 8;) {
    std::uint64_t length = 0;
    std::memcpy(&length, bytes.data() + at + 4, sizeof length);
    out.push_back(bytes.substr(at, 12 + length));
    at += 12 + length;
  }
  return out;
}

// Header of `original` + blocks, with the size and checksum made right again.
std::string seal(const std::string& original, const std::vector<std::string>& blocks) {
  std::string b = original.substr(0, 20);
  for (const auto& block : blocks) b += block;
  const std::uint64_t size = b.size() + 8;
  std::memcpy(b.data() + 12, &size, sizeof size);
  const std::uint64_t sum = fnv1a64(b);
  return b.append(reinterpret_cast<const char*>(&sum), sizeof sum);
}

// decode must refuse `bytes` with a one-line message naming the source and containing `what`.
void require_refused(const std::string& bytes, const std::string& what) {
  try {
    decode_checkpoint(bytes, "ck.bin");
    FAIL("accepted a checkpoint that should be refused for: " << what);
  } catch (const CheckpointError& e) {
    const std::string msg = e.what();
    INFO(msg);
    CHECK(msg.rfind("ck.bin: ", 0) == 0);
    CHECK(msg.find(what) != std::string::npos);
    CHECK(msg.find('\n') == std::string::npos);
  }
}

}  // namespace

TEST_CASE("checkpoint: 2N steps = N steps + restart + N steps, bit for bit (free drop)", "[checkpoint]") {
  require_restart_identical("drop", case_scene("laplace.toml", {"drop.L_over_dx=10"}));
}

TEST_CASE("checkpoint: 2N steps = N steps + restart + N steps, bit for bit (drop on a wall)", "[checkpoint]") {
  require_restart_identical("wall", case_scene("contact_angle.toml", {"drop.L_over_dx=10"}));
}

TEST_CASE("checkpoint: 2N steps = N steps + restart + N steps, bit for bit (cylinder impact)", "[checkpoint]") {
  // Gravity about the hydrostatic datum, a dynamic body (the BODY block) and its float/sink watch,
  // whose deepest depth so far is in the PROB block.
  const Scene scene = case_scene("vella_impact.toml", {"drop.L=1.6", "drop.L_over_dx=16", "drop.height=0.8",
                                                       "wall.1.point_x=-0.8", "wall.2.point_x=0.8",
                                                       "body.centre_y=1.11", "body.velocity_y=-2"});
  REQUIRE(scene.probe.body_watch.enabled);
  require_restart_identical("impact", scene);
}

TEST_CASE("body watch: a run stopped before t_end leaves the float/sink outcome open", "[checkpoint]") {
  // The body is in contact when the run stops; only the time limit t_end may decide "floats, held
  // by its menisci at the end of the run": a stop by signal, wall time, step or max_steps may not.
  const Scene scene = case_scene("vella_impact.toml", {"drop.L=1.6", "drop.L_over_dx=16", "drop.height=0.8",
                                                       "wall.1.point_x=-0.8", "wall.2.point_x=0.8",
                                                       "body.centre_y=0.95", "body.velocity_y=-2"});
  const TempDir dir("fvpm_test_checkpoint_open");
  const RunResult stopped = run_into(scene, dir.path / "stopped", N);
  REQUIRE(stopped.stop == StopKind::at_step);
  const RunResult limited = run_into(scene, dir.path / "limited");
  REQUIRE(limited.stop == StopKind::max_steps);
  for (const RunResult* r : {&stopped, &limited}) {
    REQUIRE(find_probe<BodyWatchProbe>(*r) != nullptr);
    REQUIRE(r->history.back().body_contacts > 0);  // the menisci are attached: "floats" would be wrong
    CHECK(body_outcome(*r) == "open");
  }
}

TEST_CASE("checkpoint: encode and decode are inverse", "[checkpoint]") {
  const RunState rs = sample_state();
  const std::string bytes = encode_checkpoint(rs, 7);
  const Checkpoint c = decode_checkpoint(bytes, "ck.bin");
  CHECK(c.scene_hash == 7);
  const RunState& back = c.run;
  require_same_state(rs.s, back.s);
  CHECK(back.step == rs.step);
  CHECK(back.t == rs.t);
  CHECK(back.snapshots == rs.snapshots);
  CHECK(back.history[1].limiter == DtLimiter::capillary);
  CHECK(same_bits(back.history[1].probe, rs.history[1].probe));
  REQUIRE(back.probes.size() == 2);
  CHECK(back.probes[1].name == "body_watch");
  CHECK(back.probes[1].values == rs.probes[1].values);
  CHECK(encode_checkpoint(back, 7) == bytes);
  CHECK(seal(bytes, split_blocks(bytes)) == bytes);  // the test's own view of the layout holds
}

TEST_CASE("checkpoint: damaged, foreign and incompatible files are refused", "[checkpoint]") {
  const std::string good = encode_checkpoint(sample_state(), 7);
  require_refused(good.substr(0, good.size() / 2), "truncated checkpoint");
  require_refused(good.substr(0, 10), "truncated checkpoint");
  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x01;
  require_refused(flipped, "checksum mismatch");
  require_refused("# a scene, not a checkpoint\n", "not an fvpm checkpoint");
  std::string newer = good;
  newer[8] = 4;
  require_refused(newer, "format version 4");
  require_refused(good + "x", "damaged checkpoint");

  std::vector<std::string> blocks = split_blocks(good);
  const std::string rigid("RIGD\0\0\0\0\0\0\0\0", 12);  // a block a later fvpm might add
  require_refused(seal(good, {blocks[0], blocks[1], blocks[2], blocks[3], rigid}), "unknown checkpoint block 'RIGD'");
  require_refused(seal(good, {blocks[0], blocks[1], blocks[2]}), "no block 'SNAP'");
  require_refused(seal(good, {blocks[0], blocks[1], blocks[1], blocks[2], blocks[3]}), "'PART' appears twice");

  // A neighbour build that does not fit the particles (NBRS).
  RunState odd = sample_state();
  const std::size_t n = odd.s.x.size();
  odd.x_built = {0.0, 1.0};
  odd.y_built = {0.0};
  require_refused(encode_checkpoint(odd, 7), "neighbour build of 2 / 1 positions");
  odd.x_built = odd.y_built = std::vector<double>(n + 1, 0.0);
  odd.ghosts = {{static_cast<int>(n)}, {across_x}};
  require_refused(encode_checkpoint(odd, 7), "ghost source");
  odd.ghosts = {{0}, {across_x | across_y | 4}};
  require_refused(encode_checkpoint(odd, 7), "ghost reflection 7 out of range");
  odd.ghosts = {{0}, {}};
  require_refused(encode_checkpoint(odd, 7), "1 ghost sources and 0 ghost reflections");
}

TEST_CASE("checkpoint: a valid checksum over an impossible state is refused", "[checkpoint]") {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  RunState bad = sample_state();
  bad.t = nan;
  require_refused(encode_checkpoint(bad, 7), "t = nan: must be finite");
  bad = sample_state();
  bad.t = -1.0;
  require_refused(encode_checkpoint(bad, 7), "t = -1: must be >= 0");
  bad = sample_state();
  bad.s.px[3] = inf;
  require_refused(encode_checkpoint(bad, 7), "px[3] = inf: must be finite");
  bad = sample_state();
  bad.s.m[2] = 0.0;
  require_refused(encode_checkpoint(bad, 7), "particle 2: m = 0");
  bad = sample_state();
  bad.probes[0].values[0] = nan;
  require_refused(encode_checkpoint(bad, 7), "probe 'rayleigh' state[0] = nan");
  bad = sample_state();
  bad.probes[0].values[0] = inf;  // no surface tension: no Rayleigh period
  CHECK_NOTHROW(decode_checkpoint(encode_checkpoint(bad, 7), "ck.bin"));
}

TEST_CASE("checkpoint: read_checkpoint names the file it refuses", "[checkpoint]") {
  const TempDir dir("fvpm_test_checkpoint_read");
  const fs::path path = dir.path / "checkpoint.bin";
  write_checkpoint(path, sample_state(), 7);
  CHECK(read_checkpoint(path, 7).step == 12);
  CHECK(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()) == 1);  // no temporary left
  const std::string bytes = test::slurp(path);
  write_file_atomic(path, bytes.substr(0, bytes.size() - 1));
  REQUIRE_THROWS_WITH(read_checkpoint(path, 7), Catch::Contains(path.string() + ": truncated checkpoint"));
  write_checkpoint(path, sample_state(), 8);
  REQUIRE_THROWS_WITH(read_checkpoint(path, 7),
                      Catch::Contains(path.string() + ": checkpoint of scene 0000000000000008, not of this scene"));
  REQUIRE_THROWS_WITH(read_checkpoint(dir.path / "none.bin", 7), Catch::Contains("none.bin: cannot read checkpoint"));
  REQUIRE_THROWS_AS(read_checkpoint(dir.path / "none.bin", 7), IoError);  // a path, not its content: exit 3
  REQUIRE_THROWS_AS(read_checkpoint(dir.path, 7), IoError);               // a folder
}

TEST_CASE("checkpoint: 2N steps = N steps + restart + N steps, bit for bit (half bath on a symmetry line)",
          "[checkpoint]") {
  // Mirror ghosts, chosen anew at each list build, and a body in contact across the restart. With a
  // list rebuilt from the restart's positions this scene drifts by 1e-18 from step 256 on (the
  // restarted run's next build), so the run goes 150 steps past the restart.
  require_restart_identical("mirror", case_scene("vella_impact.toml",
                                                 {"drop.L=0.8", "drop.L_over_dx=8", "drop.centre_x=0.4", "drop.height=0.8",
                                                  "symmetry.enabled=true", "symmetry.x=0", "wall.2.point_x=0.8",
                                                  // wall 1 (the left wall) becomes a far lid: a symmetry scene has none
                                                  "wall.1.point_x=0", "wall.1.point_y=5", "wall.1.normal_x=0",
                                                  "wall.1.normal_y=-1", "body.centre_y=1.02", "body.velocity_y=-2",
                                                  "run.max_steps=300"}),
                            150);
}

TEST_CASE("checkpoint: 2N steps = N steps + restart + N steps, bit for bit (quarter drop on two lines)",
          "[checkpoint][mirror]") {
  // Ghosts across either line and the corner ghosts: the NBRS block keeps each ghost's reflection.
  require_restart_identical("quarter", case_scene("laplace.toml", {"drop.L_over_dx=10", "symmetry.enabled=true",
                                                                   "symmetry.horizontal=true"}));
}
