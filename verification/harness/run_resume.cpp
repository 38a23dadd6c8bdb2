// Resume bookkeeping of run folders (run_resume.hpp).
#include "harness/run_resume.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "fvpm/checkpoint.hpp"
#include "fvpm/output.hpp"
#include "fvpm/run_info.hpp"
#include "fvpm/scene.hpp"

namespace fvpm::verify {

namespace {
namespace fs = std::filesystem;
constexpr const char* key_file = "resume.key";
constexpr const char* status_file = "exit_status";

std::string read_all(const fs::path& p) {
  std::ifstream f(p);
  if (!f) return {};
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}
// The step of a folder's checkpoint; -1 when it has none or it cannot be read (a damaged copy is
// never preferred).
long checkpoint_step(const fs::path& dir) {
  try {
    return fs::exists(dir / "checkpoint.bin") ? load_checkpoint(dir / "checkpoint.bin").run.step : -1;
  } catch (const CheckpointError&) {
    return -1;
  }
}
}  // namespace

std::string resume_key(const Scene& scene) {
  const RunInfo i = run_info();
  return fmt::format("scene_hash: {}\nsource_hash: {}\ncompiler: {}\nflags: {}\nbuild_type: {}\n",
                     hash_hex(scene.scene_hash()), i.source_hash, i.compiler, i.flags, i.build_type);
}

ResumeAction resume_action(const fs::path& dir, const std::string& key) {
  if (read_all(dir / key_file) != key) return ResumeAction::fresh;
  if (read_all(dir / status_file) == "0\n") return ResumeAction::reuse;
  return fs::exists(dir / "checkpoint.bin") ? ResumeAction::restart : ResumeAction::fresh;
}

void mark_run_started(const fs::path& dir, const std::string& key, ResumeAction action) {
  fs::remove(dir / status_file);
  if (action == ResumeAction::fresh) fs::remove(dir / "checkpoint.bin");
  write_file_atomic(dir / key_file, key);
}

void mark_run_ended(const fs::path& dir, int exit_status) {
  write_file_atomic(dir / status_file, fmt::format("{}\n", exit_status));
}

bool seed_from_archive(const fs::path& dir, const fs::path& archived, const std::string& key) {
  const ResumeAction local = resume_action(dir, key), copy = resume_action(archived, key);
  if (local == ResumeAction::reuse || copy == ResumeAction::fresh) return false;
  if (copy == ResumeAction::restart && local == ResumeAction::restart && checkpoint_step(archived) <= checkpoint_step(dir))
    return false;
  if (copy == ResumeAction::restart && checkpoint_step(archived) < 0) return false;
  // Copied beside, then renamed: an interrupted copy never looks like a run folder.
  const fs::path part = dir.string() + ".from_archive";
  fs::remove_all(part);
  fs::create_directories(part);
  fs::copy(archived, part, fs::copy_options::recursive);
  fs::remove_all(dir);
  fs::rename(part, dir);
  return true;
}

}  // namespace fvpm::verify
