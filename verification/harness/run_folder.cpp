// Run folders: resume bookkeeping (run_folder.hpp).
#include "harness/run_folder.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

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

long checkpoint_step(const fs::path& dir) {
  try {
    return fs::exists(dir / "checkpoint.bin") ? load_checkpoint(dir / "checkpoint.bin").run.step : -1;
  } catch (const CheckpointError&) {
    return -1;
  }
}

}  // namespace fvpm::verify
