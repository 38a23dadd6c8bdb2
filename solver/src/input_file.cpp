#include "fvpm/input_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include <fmt/format.h>

#include "fvpm/errors.hpp"

namespace fvpm {

std::uintmax_t physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<std::uintmax_t>(pages) * static_cast<std::uintmax_t>(page) : 0;
}

std::uintmax_t checked_input_size(const std::filesystem::path& path, std::uintmax_t limit, std::string_view what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (path.empty()) throw IoError(fmt::format("cannot read {}: the path is empty", what));
  if (!fs::exists(st))
    throw IoError(fmt::format("{}: cannot read {}: {}", path.string(), what,
                              ec ? ec.message() : std::string("No such file or directory")));
  if (fs::is_directory(st)) throw IoError(fmt::format("{}: cannot read {}: it is a folder, not a file", path.string(), what));
  if (!fs::is_regular_file(st))
    throw IoError(fmt::format("{}: cannot read {}: not a regular file (a device, FIFO or socket)", path.string(), what));
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw IoError(fmt::format("{}: cannot read {}: {}", path.string(), what, ec.message()));
  if (size > limit)
    throw InputError(fmt::format("{}: {} bytes, more than the {} limit of {} bytes", path.string(), size, what, limit));
  return size;
}

std::ifstream open_input_file(const std::filesystem::path& path, std::uintmax_t limit, std::string_view what) {
  checked_input_size(path, limit, what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(fmt::format("{}: cannot read {}: {}", path.string(), what, std::strerror(errno)));
  return in;
}

std::string read_input_file(const std::filesystem::path& path, std::uintmax_t limit, std::string_view what) {
  const std::uintmax_t size = checked_input_size(path, limit, what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(fmt::format("{}: cannot read {}: {}", path.string(), what, std::strerror(errno)));
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  // A file that changed size between the check and the read is read as far as it goes.
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw IoError(fmt::format("{}: cannot read {}: {}", path.string(), what, std::strerror(errno)));
  return bytes;
}

}  // namespace fvpm
