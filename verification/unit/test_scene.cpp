// Scene files: round trip, strict keys and types, ranges, --set overrides, one-line messages.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "fvpm/scene.hpp"

using fvpm::Scene;
using fvpm::SceneError;

namespace {

// The message of the SceneError that parsing `text` raises ("" if none).
std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    fvpm::parse_scene(text, "scene.toml", sets);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

bool one_line(const std::string& s) { return !s.empty() && s.find('\n') == std::string::npos; }

const char* full_scene = R"(
[run]
name = "drop 2"
t_end = 0.25
cfl = 0.3
rk_stages = 3
max_steps = 5000
threads = 2

[fluid]
rho0 = 1000
c0 = 20.5
gamma = 7.0
mu = 0.0166
sigma = 0.0728

[kernel]
R_over_dx = 1.2

[ausm]
M_inf = 0.1
K_p = 0.3
K_u = 0.7
sigma_p = 0.9

[drop]
shape = "circle"
L = 0.002
L_over_dx = 50
centre_x = -0.1
centre_y = 0.123456789012345678
jitter = 0.2
seed = 4000000000

[gravity]
g_y = -9.81

[[wall]]
point_y = -0.001
theta_e = 60

[[wall]]
point_x = 1e-3
normal_x = -1
normal_y = 0
theta_e = 120.5

[output]
history_every = 5
snapshots = 20
progress = false
)";

}  // namespace

TEST_CASE("scene: an empty file gives the defaults", "[scene]") {
  const Scene s = fvpm::parse_scene("", "empty.toml");
  CHECK(s == Scene{});
  CHECK(s.source == "empty.toml");
  CHECK(s.walls.empty());
}

TEST_CASE("scene: a full file is read into every member", "[scene]") {
  const Scene s = fvpm::parse_scene(full_scene, "full.toml");
  CHECK(s.run.name == "drop 2");
  CHECK(s.run.rk_stages == 3);
  CHECK(s.run.max_steps == 5000);
  CHECK(s.fluid.rho0 == 1000.0);  // TOML integer accepted for a real key
  CHECK(s.fluid.mu == 0.0166);
  CHECK(s.drop.shape == "circle");
  CHECK(s.drop.seed == 4000000000u);
  CHECK(s.drop.centre_y == 0.123456789012345678);
  CHECK(s.gravity.g_x == 0.0);
  CHECK(s.gravity.g_y == -9.81);
  REQUIRE(s.walls.size() == 2);
  CHECK(s.walls[0].theta_e == 60.0);
  CHECK(s.walls[0].normal_y == 1.0);  // default
  CHECK(s.walls[1].normal_x == -1.0);
  CHECK(s.walls[1].theta_e == 120.5);
  CHECK_FALSE(s.output.progress);
}

TEST_CASE("scene: to_toml parses back to an identical scene", "[scene]") {
  const Scene a = fvpm::parse_scene(full_scene, "full.toml");
  const std::string text = a.to_toml();
  const Scene b = fvpm::parse_scene(text, "resolved.toml");
  CHECK(a == b);
  CHECK(b.to_toml() == text);
  CHECK(a.scene_hash() == b.scene_hash());
  CHECK(fvpm::hash_hex(a.scene_hash()).size() == 16);

  // Defaults round-trip too, and a changed value changes the hash.
  const Scene d = fvpm::parse_scene(Scene{}.to_toml(), "defaults.toml");
  CHECK(d == Scene{});
  Scene e = a;
  e.fluid.mu = 0.0167;
  CHECK(e.scene_hash() != a.scene_hash());
  // The source name is not part of the scene.
  Scene f = a;
  f.source = "elsewhere.toml";
  CHECK(f.scene_hash() == a.scene_hash());
  // Nor is the thread count (runs are bit-identical on any number of threads).
  Scene g = a;
  g.run.threads = a.run.threads + 3;
  CHECK(g.scene_hash() == a.scene_hash());
}

TEST_CASE("scene: to_toml carries a units comment on every key", "[scene]") {
  Scene s;
  s.fluid.mu = 0.0166;
  const std::string text = s.to_toml();
  CHECK(text.find("mu = 0.0166  # dynamic viscosity [Pa s]\n") != std::string::npos);
  CHECK(text.find("t_end = 1.0  # end time [s]\n") != std::string::npos);
  CHECK(text.find("cfl = 0.4  # CFL number of the time step [-]\n") != std::string::npos);
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == '[') continue;
    INFO(line);
    CHECK(line.find(" = ") != std::string::npos);
    CHECK(line.find("  # ") != std::string::npos);
  }
}

TEST_CASE("scene: FNV-1a matches the published test vectors", "[scene]") {
  CHECK(fvpm::fnv1a64("") == 0xcbf29ce484222325ull);
  CHECK(fvpm::fnv1a64("a") == 0xaf63dc4c8601ec8cull);
  CHECK(fvpm::fnv1a64("foobar") == 0x85944171f73967e8ull);
}

TEST_CASE("scene: unknown sections and keys are errors", "[scene]") {
  const auto e1 = error_of("[fluid]\nmuu = 1\n");
  CHECK(one_line(e1));
  CHECK(e1.find("scene.toml:2") != std::string::npos);
  CHECK(e1.find("'fluid.muu'") != std::string::npos);
  CHECK(e1.find("did you mean 'mu'") != std::string::npos);

  const auto e2 = error_of("[fluidz]\nmu = 1\n");
  CHECK(one_line(e2));
  CHECK(e2.find("unknown section 'fluidz'") != std::string::npos);

  const auto e3 = error_of("t_end = 1\n");
  CHECK(e3.find("unknown top-level key 't_end'") != std::string::npos);

  const auto e4 = error_of("[[wall]]\ntheta = 30\n");
  CHECK(e4.find("'wall.0.theta'") != std::string::npos);

  const auto e5 = error_of("[fluid.extra]\na = 1\n");
  CHECK(e5.find("'fluid.extra'") != std::string::npos);
}

TEST_CASE("scene: wrong types are errors", "[scene]") {
  const auto e1 = error_of("[fluid]\nmu = \"abc\"\n");
  CHECK(e1 == "scene.toml:2: key 'fluid.mu' = \"abc\": must be a number >= 0 [Pa s]");
  const auto e2 = error_of("[drop]\nL_over_dx = 50.0\n");
  CHECK(e2 == "scene.toml:2: key 'drop.L_over_dx' = 50.0: must be an integer in [4, 2000]");
  const auto e3 = error_of("[output]\nprogress = 1\n");
  CHECK(e3 == "scene.toml:2: key 'output.progress' = 1: must be true or false");
  const auto e4 = error_of("[run]\nname = 3\n");
  CHECK(e4.find("must be a string") != std::string::npos);
  const auto e5 = error_of("[wall]\ntheta_e = 30\n");
  CHECK(e5.find("must be an array of tables [[wall]]") != std::string::npos);
  const auto e6 = error_of("fluid = 3\n");
  CHECK(e6.find("must be a section [fluid]") != std::string::npos);
  const auto e7 = error_of("[fluid]\nmu = nan\n");
  CHECK(e7.find("must be a finite number") != std::string::npos);
}

TEST_CASE("scene: out-of-range values are errors naming file, key, value and range", "[scene]") {
  CHECK(error_of("[fluid]\nmu = -1\n") == "scene.toml:2: key 'fluid.mu' = -1: must be >= 0 [Pa s]");
  CHECK(error_of("[ausm]\nM_inf = 0\n") == "scene.toml:2: key 'ausm.M_inf' = 0: must be in (0, 1]");
  CHECK(error_of("[kernel]\nR_over_dx = 0.7\n") ==
        "scene.toml:2: key 'kernel.R_over_dx' = 0.7: must be in [0.75, 3]");
  CHECK(error_of("[run]\nrk_stages = 4\n") == "scene.toml:2: key 'run.rk_stages' = 4: must be one of 2, 3");
  CHECK(error_of("[run]\nrk_stages = 2.0\n") == "scene.toml:2: key 'run.rk_stages' = 2.0: must be an integer, one of 2, 3");
  CHECK(error_of("[drop]\nshape = \"blob\"\n") ==
        "scene.toml:2: key 'drop.shape' = \"blob\": must be one of square, circle, rectangle");
  CHECK(error_of("\n[[wall]]\ntheta_e = 180\n") ==
        "scene.toml:3: key 'wall.0.theta_e' = 180: must be in (0, 180) [deg]");
  CHECK(error_of("[drop]\nseed = -1\n").find("must be in [0, 4294967295]") != std::string::npos);
  CHECK(error_of("[run]\nthreads = 10000000000\n").find("must be in [0, 4096]") != std::string::npos);
}

TEST_CASE("scene: cross-field checks", "[scene]") {
  const auto e1 = error_of("[[wall]]\nnormal_x = 0\nnormal_y = 0\n");
  CHECK(e1 == "scene.toml: key 'wall.0.normal' = (0, 0): must be non-zero");
  // Jittered lattice: coverage needs R/dx >= 1/sqrt2 + sqrt2 jitter.
  const auto e2 = error_of("[kernel]\nR_over_dx = 1.0\n[drop]\njitter = 0.3\n");
  CHECK(one_line(e2));
  CHECK(e2.find("key 'kernel.R_over_dx' = 1: must be >= 1.13") != std::string::npos);
  CHECK(error_of("[kernel]\nR_over_dx = 1.2\n[drop]\njitter = 0.3\n").empty());
  // A symmetry line: the body on it, walls their own mirror images or on the modelled side.
  const auto e3 = error_of("[symmetry]\nenabled = true\n[body]\nradius = 0.1\ncentre_x = 0.5\ncentre_y = 2\n");
  CHECK(e3.find("key 'body.centre_x' = 0.5: must equal symmetry.x = 0") != std::string::npos);
  const auto e4 = error_of("[symmetry]\nenabled = true\n[[wall]]\npoint_x = -1\nnormal_x = 1\nnormal_y = 0\n");
  CHECK(e4.find("key 'wall.0.normal_x' = 1: with a symmetry line a wall must be horizontal") != std::string::npos);
  CHECK(error_of("[symmetry]\nenabled = true\n[[wall]]\npoint_x = 1\nnormal_x = -1\nnormal_y = 0\n").empty());
  CHECK(error_of("[[wall]]\nkind = \"sticky\"\n").find("key 'wall.0.kind' = \"sticky\": must be one of no_slip, free_slip") !=
        std::string::npos);
}

TEST_CASE("scene: TOML syntax errors are one line with the position", "[scene]") {
  const auto e = error_of("[fluid]\nmu = = 1\n");
  CHECK(one_line(e));
  CHECK(e.rfind("scene.toml:2:", 0) == 0);
}

TEST_CASE("scene: --set overrides numbers, bools, strings and walls", "[scene]") {
  const Scene s = fvpm::parse_scene("[[wall]]\ntheta_e = 30\n", "scene.toml",
                                    {"fluid.mu=0.01", "drop.L_over_dx = 50", "output.progress=false",
                                     "run.name=\"with quotes\"", "drop.shape=circle", "wall.0.theta_e=110",
                                     "wall.1.normal_x=1", "fluid.rho0=+2"});
  CHECK(s.fluid.mu == 0.01);
  CHECK(s.drop.L_over_dx == 50);
  CHECK_FALSE(s.output.progress);
  CHECK(s.run.name == "with quotes");
  CHECK(s.drop.shape == "circle");
  REQUIRE(s.walls.size() == 2);
  CHECK(s.walls[0].theta_e == 110.0);
  CHECK(s.walls[1].normal_x == 1.0);  // index == size appends a default wall
  CHECK(s.walls[1].normal_y == 1.0);
  CHECK(s.fluid.rho0 == 2.0);

  Scene t;
  fvpm::apply_override(t, "run.name='single'");
  CHECK(t.run.name == "single");
  fvpm::apply_override(t, "run.name=bare");
  CHECK(t.run.name == "bare");
}

TEST_CASE("scene: --set errors name --set and are validated like the file", "[scene]") {
  CHECK(error_of("", {"fluid.mu=-1"}) == "--set: key 'fluid.mu' = -1: must be >= 0 [Pa s]");
  CHECK(error_of("", {"fluid.mu=abc"}) == "--set: key 'fluid.mu' = abc: must be a number >= 0 [Pa s]");
  CHECK(error_of("", {"drop.L_over_dx=2.5"}) == "--set: key 'drop.L_over_dx' = 2.5: must be an integer in [4, 2000]");
  CHECK(error_of("", {"output.progress=yes"}) == "--set: key 'output.progress' = yes: must be true or false");
  CHECK(error_of("", {"fluid.muu=1"}).rfind("--set: unknown key 'fluid.muu'", 0) == 0);
  CHECK(error_of("", {"nothere.mu=1"}).rfind("--set: unknown section", 0) == 0);
  CHECK(error_of("", {"fluid.mu"}) == "--set: 'fluid.mu' is not key=value");
  CHECK(error_of("", {"wall.1.theta_e=50"}).find("wall index 1 out of range") != std::string::npos);
  CHECK(error_of("", {"wall.x.theta_e=50"}).find("wall.N.<key>") != std::string::npos);
  // A failed wall override leaves the scene as it was.
  Scene s;
  CHECK_THROWS_AS(fvpm::apply_override(s, "wall.0.theta_e=0"), SceneError);
  CHECK(s.walls.empty());
  // Cross-field checks see the overridden values.
  CHECK(error_of("", {"drop.jitter=0.3"}).find("'kernel.R_over_dx'") != std::string::npos);
}

TEST_CASE("scene: load_scene reads a file and names it in errors", "[scene]") {
  const auto dir = std::filesystem::temp_directory_path() / "fvpm_test_scene";
  std::filesystem::create_directories(dir);
  const auto path = (dir / "bad.toml").string();
  {
    std::ofstream(path) << "[fluid]\nmu = -1\n";
  }
  try {
    fvpm::load_scene(path);
    FAIL("no error");
  } catch (const SceneError& e) {
    CHECK(std::string(e.what()) == path + ":2: key 'fluid.mu' = -1: must be >= 0 [Pa s]");
  }
  // Overrides apply to a valid file; they do not excuse a bad value in it.
  CHECK_THROWS_AS(fvpm::load_scene(path, {"fluid.mu=0.5"}), SceneError);
  {
    std::ofstream(path) << "[fluid]\nmu = 1\n";
  }
  const Scene s = fvpm::load_scene(path, {"fluid.mu=0.5"});
  CHECK(s.fluid.mu == 0.5);
  CHECK(s.source == path);
  CHECK_THROWS_WITH(fvpm::load_scene((dir / "missing.toml").string()), Catch::Contains("cannot read scene file"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("scene: the key reference lists every key", "[scene]") {
  const auto keys = fvpm::scene_keys();
  Scene s;
  s.walls.emplace_back();
  const std::string text = s.to_toml();
  std::set<std::string> seen;
  for (const auto& k : keys) {
    INFO(k.key);
    CHECK(seen.insert(k.key).second);
    const std::string name = k.key.substr(k.key.rfind('.') + 1);
    CHECK(text.find("\n" + name + " = " + k.default_value + "  # " + k.help) != std::string::npos);
  }
  CHECK(keys.size() > 30);
  const std::string ref = fvpm::scene_reference();
  CHECK(ref.find("fluid.mu") != std::string::npos);
  CHECK(ref.find("wall.N.theta_e") != std::string::npos);
}
