// FileLock (file_lock.hpp).
#include "fvpm/file_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "fvpm/errors.hpp"

namespace fvpm {

namespace {
std::string host_name() {
  char name[256] = {};
  return gethostname(name, sizeof name - 1) == 0 ? std::string(name) : std::string("?");
}
}  // namespace

FileLock::FileLock(std::filesystem::path file) : file_(std::move(file)) {
  fd_ = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd_ < 0) throw IoError(fmt::format("cannot open '{}': {}", file_.string(), std::strerror(errno)));
  if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) take();
}

void FileLock::wait() {
  while (!held_) {
    if (::flock(fd_, LOCK_EX) == 0)
      take();
    else if (errno != EINTR)
      throw IoError(fmt::format("cannot lock '{}': {}", file_.string(), std::strerror(errno)));
  }
}

void FileLock::take() {
  held_ = true;
  const std::string who = fmt::format("{} {}\n", host_name(), ::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, who.data(), who.size(), 0) != static_cast<ssize_t>(who.size()))
    throw IoError(fmt::format("cannot write '{}': {}", file_.string(), std::strerror(errno)));
}

std::string FileLock::holder_line() const {
  std::ifstream f(file_);
  std::string host, pid;
  if (!(f >> host >> pid)) return fmt::format("{} is held by another process", file_.string());
  return fmt::format("{} is held by pid {} on {}", file_.string(), pid, host);
}

FileLock::~FileLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases the lock
}

}  // namespace fvpm
