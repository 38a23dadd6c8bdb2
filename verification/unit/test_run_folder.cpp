// The harness's run folders (verification/harness/run_folder.hpp): what a rerun does with a folder,
// from its key, its exit status and its checkpoint; and the lock that keeps two callers out of one.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <fstream>
#include <string>

#include "fvpm/checkpoint.hpp"
#include "fvpm/run_info.hpp"
#include "fvpm/scene.hpp"
#include "harness/impact_scene.hpp"
#include "harness/run_folder.hpp"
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

TEST_CASE("run lock: a second holder of a folder is refused while the first holds it, then admitted", "[resume]") {
  test::TempDir tmp("fvpm_test_lock");
  std::string told;
  {
    const RunLock first(tmp.path);
    REQUIRE(first.held());
    const RunLock second(tmp.path);  // another open file description: flock sees a second caller
    CHECK_FALSE(second.held());
    CHECK(second.holder_line().find("held by pid " + std::to_string(::getpid())) != std::string::npos);
  }
  const RunLock again(tmp.path, [&](const std::string& line) { told = line; });
  CHECK(again.held());
  CHECK(told.empty());  // free again: no wait, nothing said
}
