// Run folders: resume bookkeeping and the lock (run_folder.hpp).
#include "harness/run_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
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

std::string host_name() {
  char name[256] = {};
  return gethostname(name, sizeof name - 1) == 0 ? std::string(name) : std::string("?");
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

RunLock::RunLock(const fs::path& dir) : file_(dir / "run.lock") {
  fd_ = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd_ < 0) throw std::runtime_error(fmt::format("cannot open {}: {}", file_.string(), std::strerror(errno)));
  held_ = ::flock(fd_, LOCK_EX | LOCK_NB) == 0;
  if (!held_) return;
  const std::string who = fmt::format("{} {}\n", host_name(), ::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, who.data(), who.size(), 0) != static_cast<ssize_t>(who.size()))
    throw std::runtime_error(fmt::format("cannot write {}: {}", file_.string(), std::strerror(errno)));
}

void RunLock::wait() {
  while (::flock(fd_, LOCK_EX) != 0)
    if (errno != EINTR) throw std::runtime_error(fmt::format("cannot lock {}: {}", file_.string(), std::strerror(errno)));
  held_ = true;
}

std::string RunLock::holder_line() const {
  std::string who = read_all(file_);
  while (!who.empty() && (who.back() == '\n' || who.back() == ' ')) who.pop_back();
  const auto space = who.find(' ');
  return space == std::string::npos ? fmt::format("{} is held by another caller", file_.string())
                                    : fmt::format("{} is held by pid {} on {}", file_.string(), who.substr(space + 1),
                                                  who.substr(0, space));
}

RunLock::~RunLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases the lock
}

}  // namespace fvpm::verify
