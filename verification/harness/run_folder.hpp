#pragma once
// A solver run's folder is the unit of a long tier: what it holds decides what a rerun does. The
// harness keeps two small files in it: resume.key (the resolved scene's hash and the solver build,
// see resume_key) and exit_status (written when the process ends). A folder whose key matches and
// whose run exited 0 is read back as it stands; one whose key matches and that left a checkpoint
// continues from it; anything else runs afresh. Runs are deterministic, and a restart is
// bit-identical to a run that never stopped, so a tier continued any number of times reports the
// numbers of a single pass. A RunLock keeps two callers (two fvpm_verify processes on one --out, on
// one machine or on nodes sharing the file system) out of one folder at once.
#include <filesystem>
#include <string>

#include "fvpm/file_lock.hpp"

namespace fvpm {
struct Scene;
}

namespace fvpm::verify {

enum class ResumeAction { fresh, reuse, restart };

// The scene's hash and this build's solver: source hash, compiler, flags, build type.
std::string resume_key(const Scene& scene);
// What a run of `key` does with the run folder `dir`.
ResumeAction resume_action(const std::filesystem::path& dir, const std::string& key);
// Before a process starts (action fresh or restart): records its key and clears the previous exit
// status; a fresh run also removes an old checkpoint, which a later restart must never pick up.
void mark_run_started(const std::filesystem::path& dir, const std::string& key, ResumeAction action);
// After it ends: the process's exit status (0 = finished).
void mark_run_ended(const std::filesystem::path& dir, int exit_status);
// The step of the folder's checkpoint; -1 when it has none or it cannot be read.
long checkpoint_step(const std::filesystem::path& dir);

// The lock on DIR/run.lock (fvpm/file_lock.hpp), held for the object's lifetime. When another
// caller holds it, `on_wait` is called once with a line naming the holder and the constructor waits
// for it: a duplicate submission then reads back the finished run.
class RunLock {
 public:
  template <class OnWait>
  RunLock(const std::filesystem::path& dir, OnWait&& on_wait) : lock_(dir / "run.lock") {
    if (lock_.held()) return;
    on_wait(lock_.holder_line());
    lock_.wait();
  }
  explicit RunLock(const std::filesystem::path& dir) : lock_(dir / "run.lock") {}  // tries once: held() tells
  bool held() const { return lock_.held(); }
  std::string holder_line() const { return lock_.holder_line(); }

 private:
  FileLock lock_;
};

}  // namespace fvpm::verify
