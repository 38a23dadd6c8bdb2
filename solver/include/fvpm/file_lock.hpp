#pragma once
// An exclusive advisory lock on a file (flock), held for the object's lifetime: what keeps two
// processes out of one output folder. The holder writes "HOST PID" into the file, so a refused
// caller can say who holds it. flock is per open file description, so two objects on one file
// exclude each other within one process too.
#include <filesystem>
#include <string>

namespace fvpm {

class FileLock {
 public:
  // Opens (creates) `file`, never through a symbolic link, and tries once to take the lock; throws
  // std::runtime_error naming the file when it cannot be opened.
  explicit FileLock(std::filesystem::path file);
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

  bool held() const { return held_; }
  // Blocks until the lock is free, then takes it.
  void wait();
  // "FILE is held by pid P on HOST", from what the holder wrote.
  std::string holder_line() const;

 private:
  void take();
  std::filesystem::path file_;
  int fd_ = -1;
  bool held_ = false;
};

}  // namespace fvpm
