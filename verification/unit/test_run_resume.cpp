// Resume bookkeeping of the harness's run folders (verification/harness/run_resume.hpp): what
// fvpm_verify --resume does with a folder, from its key, its exit status and its checkpoint.
#include <catch2/catch.hpp>

#include <fstream>

#include "fvpm/checkpoint.hpp"
#include "fvpm/run_info.hpp"
#include "fvpm/scene.hpp"
#include "harness/impact_scene.hpp"
#include "harness/run_resume.hpp"
#include "test_files.hpp"

using namespace fvpm;
using namespace fvpm::verify;

namespace {
void touch_checkpoint(const std::filesystem::path& dir) { std::ofstream(dir / "checkpoint.bin") << "state"; }
}  // namespace

TEST_CASE("resume: the key names the scene and the build, not the thread count", "[resume]") {
  Impact a;
  a.F = 3.0;
  Impact b = a;
  b.F = 3.1;
  Scene threaded = impact_scene(a);
  threaded.run.threads = 2;
  CHECK(resume_key(impact_scene(a)) == resume_key(threaded));
  CHECK(resume_key(impact_scene(a)) != resume_key(impact_scene(b)));
  CHECK(resume_key(threaded).find(run_info().source_hash) != std::string::npos);
}

TEST_CASE("resume: a folder is reused only when finished, continued only from its own checkpoint", "[resume]") {
  test::TempDir tmp("fvpm_test_resume");
  const auto& dir = tmp.path;
  Impact a;
  Impact b = a;
  b.F = a.F + 1.0;
  const std::string key = resume_key(impact_scene(a)), other = resume_key(impact_scene(b));

  CHECK(resume_action(dir, key) == ResumeAction::fresh);  // nothing there
  mark_run_started(dir, key, ResumeAction::fresh);
  CHECK(resume_action(dir, key) == ResumeAction::fresh);  // started, no checkpoint yet
  touch_checkpoint(dir);
  CHECK(resume_action(dir, key) == ResumeAction::restart);  // killed after a checkpoint
  mark_run_ended(dir, 143);
  CHECK(resume_action(dir, key) == ResumeAction::restart);  // interrupted by SIGTERM
  CHECK(resume_action(dir, other) == ResumeAction::fresh);  // another scene never takes it over
  mark_run_ended(dir, 0);
  CHECK(resume_action(dir, key) == ResumeAction::reuse);
  CHECK(resume_action(dir, other) == ResumeAction::fresh);

  // A fresh run of another scene clears the old run's status and checkpoint: if it is killed
  // before its own first checkpoint, it starts again rather than from the old state.
  mark_run_started(dir, other, ResumeAction::fresh);
  CHECK_FALSE(std::filesystem::exists(dir / "checkpoint.bin"));
  CHECK(resume_action(dir, other) == ResumeAction::fresh);
  CHECK(resume_action(dir, key) == ResumeAction::fresh);

  // A restart keeps the checkpoint it continues from.
  touch_checkpoint(dir);
  mark_run_started(dir, other, ResumeAction::restart);
  CHECK(std::filesystem::exists(dir / "checkpoint.bin"));
  CHECK(resume_action(dir, other) == ResumeAction::restart);
}

namespace {
// A real checkpoint at `step` (seed_from_archive compares the steps of two checkpoints).
void write_checkpoint_at(const std::filesystem::path& dir, long step) {
  RunState state;
  state.step = step;
  state.s.x = state.s.y = state.s.m = state.s.px = state.s.py = state.s.R = state.s.V_evolved = {1.0};
  write_checkpoint(dir / "checkpoint.bin", state, 1);
}
}  // namespace

TEST_CASE("resume: an archived folder replaces a local one only when it is the same run further along", "[resume]") {
  test::TempDir tmp("fvpm_test_seed");
  const auto dir = tmp.path / "data" / "run", archived = tmp.path / "archive" / "run";
  std::filesystem::create_directories(archived);
  Impact a;
  Impact b = a;
  b.F = a.F + 1.0;
  const std::string key = resume_key(impact_scene(a)), other = resume_key(impact_scene(b));

  CHECK_FALSE(seed_from_archive(dir, tmp.path / "archive" / "absent", key));  // nothing archived
  mark_run_started(archived, key, ResumeAction::fresh);
  CHECK_FALSE(seed_from_archive(dir, archived, key));  // archived before its first checkpoint
  write_checkpoint_at(archived, 4000);
  CHECK_FALSE(seed_from_archive(dir, archived, other));  // another scene's (or build's) run
  REQUIRE(seed_from_archive(dir, archived, key));         // no local folder: the copy starts it
  CHECK(resume_action(dir, key) == ResumeAction::restart);
  CHECK_FALSE(std::filesystem::exists(dir.string() + ".from_archive"));

  write_checkpoint_at(dir, 6000);  // the local run went on: an older copy never replaces it
  CHECK_FALSE(seed_from_archive(dir, archived, key));
  write_checkpoint_at(archived, 8000);
  CHECK(seed_from_archive(dir, archived, key));
  CHECK(load_checkpoint(dir / "checkpoint.bin").run.step == 8000);

  mark_run_ended(archived, 0);  // finished in the archive: taken over any local checkpoint
  CHECK(seed_from_archive(dir, archived, key));
  CHECK(resume_action(dir, key) == ResumeAction::reuse);
  CHECK_FALSE(seed_from_archive(dir, archived, key));  // finished here too: nothing to take

  // A local folder of another key (an older build's run) gives way to the archived run of this one.
  mark_run_started(dir, other, ResumeAction::fresh);
  CHECK(seed_from_archive(dir, archived, key));
  CHECK(resume_action(dir, key) == ResumeAction::reuse);
}

TEST_CASE("resume: a build proven equivalent takes over the runs of the one it replaced", "[resume]") {
  test::TempDir tmp("fvpm_test_equivalent");
  const std::string a = "0123456789abcdef", b = "fedcba9876543210", c = "00000000000000aa", d = "11111111111111bb";
  const auto key_of = [](const std::string& hash) {
    return "scene_hash: 2b1a6833e4140aff\nsource_hash: " + hash + "\ncompiler: GCC 12.2.0\n";
  };
  const EquivalentSources eq({{a, b}, {b, c}});  // two refactors in a row
  CHECK(eq.equivalent(a, c));
  CHECK(eq.equivalent(c, a));
  CHECK_FALSE(eq.equivalent(a, d));
  CHECK(same_run(key_of(a), key_of(c), eq));
  CHECK_FALSE(same_run(key_of(a), key_of(d), eq));
  CHECK_FALSE(same_run(key_of(a), key_of(c), EquivalentSources{}));
  // Only the source hash may differ: another scene or compiler is another run.
  std::string other_scene = key_of(a);
  other_scene.replace(other_scene.find("2b1a"), 4, "3b1a");
  CHECK_FALSE(same_run(other_scene, key_of(c), eq));

  const auto dir = tmp.path / "run";
  std::filesystem::create_directories(dir);
  mark_run_started(dir, key_of(a), ResumeAction::fresh);
  mark_run_ended(dir, 0);
  CHECK(resume_action(dir, key_of(b), eq) == ResumeAction::reuse);
  CHECK(resume_action(dir, key_of(b)) == ResumeAction::fresh);
  CHECK(resume_action(dir, key_of(d), eq) == ResumeAction::fresh);

  const auto file = tmp.path / "equivalent-sources.txt";
  std::ofstream(file) << "# earlier later evidence\n\n" << a << " " << b << "  2026-12-22: 8 runs identical\n";
  CHECK(load_equivalent_sources(file).equivalent(b, a));
  CHECK_FALSE(load_equivalent_sources(tmp.path / "absent.txt").equivalent(a, b));
  std::ofstream(file, std::ios::app) << a << " not-a-hash\n";
  CHECK_THROWS_WITH(load_equivalent_sources(file), Catch::Contains("equivalent-sources.txt:4"));
}
