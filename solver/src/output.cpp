// Output files: atomic writes, folder checks, CSV tables.
#include "fvpm/output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

#include "fvpm/errors.hpp"

namespace fvpm {

namespace fs = std::filesystem;

fs::path temporary_name(const fs::path& path) {
  static std::atomic<unsigned long> count{0};
  fs::path tmp = path;
  tmp += fmt::format(".tmp.{}.{}", ::getpid(), count++);
  return tmp;
}

void write_file_atomic(const fs::path& path, const std::string& content) {
  // The rename below would replace whatever has the name: never a link, a device, a FIFO or a
  // folder (as root, `--out /dev/null` would otherwise put a regular file in its place).
  std::error_code status_ec;
  const fs::file_status st = fs::symlink_status(path, status_ec);
  if (fs::exists(st) && !fs::is_regular_file(st))
    throw IoError(fmt::format("cannot write '{}': it exists and is not a regular file (a link, device, FIFO or "
                              "folder); it is left as it is",
                              path.string()));
  const fs::path tmp = temporary_name(path);
  // A new file only (O_EXCL), never through a link at the temporary's name (O_NOFOLLOW). stdio on
  // it rather than iostreams: every failing call sets errno, so the message can say why.
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  std::FILE* f = fd >= 0 ? ::fdopen(fd, "wb") : nullptr;
  if (!f) {
    const int err = errno;
    if (fd >= 0) ::close(fd);
    throw IoError(fmt::format("cannot write '{}': {}", path.string(), std::strerror(err)));
  }
  const bool wrote = std::fwrite(content.data(), 1, content.size(), f) == content.size() && std::fflush(f) == 0;
  int err = wrote ? 0 : errno;
  if (std::fclose(f) != 0 && err == 0) err = errno;
  if (err == 0 && !wrote) err = EIO;
  std::error_code ec;
  if (err == 0) {
    fs::rename(tmp, path, ec);
    if (!ec) return;
  }
  const std::string why = err ? std::strerror(err) : ec.message();
  std::error_code ignored;
  fs::remove(tmp, ignored);
  throw IoError(fmt::format("cannot write '{}': {}", path.string(), why));
}

void ensure_output_dir(const fs::path& dir) {
  std::error_code ec;
  // Never through a link: the files would land wherever it points.
  if (fs::is_symlink(fs::symlink_status(dir, ec)))
    throw IoError(fmt::format("output folder '{}' is a symbolic link; give the folder itself", dir.string()));
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw IoError(fmt::format("output folder '{}' exists but is not a folder", dir.string()));
  fs::create_directories(dir, ec);
  if (ec) throw IoError(fmt::format("output folder '{}': cannot create: {}", dir.string(), ec.message()));
  // Permission bits do not tell the whole story (read-only mounts, root, ACLs): try a file.
  // Named as a temporary (*.tmp): a run killed right here leaves nothing that looks like a result.
  const fs::path probe = dir / ".fvpm_write_probe.tmp";
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  if (!f)
    throw IoError(fmt::format("output folder '{}' is not writable: {}", dir.string(), std::strerror(errno)));
  std::fclose(f);
  fs::remove(probe, ec);
}

bool is_previous_run_file(const std::string& name) {
  // What a run writes besides scene.toml: a fresh run that stops early or goes unstable must not
  // leave its predecessor's results beside its own.
  for (const char* own : {"run.pvd", "unstable.vtp", "checkpoint.bin", "final.csv", "summary.json", "history.csv"})
    if (name == own) return true;
  const std::string prefix = "snap_";
  if (name.rfind(prefix, 0) != 0) return false;
  std::size_t k = prefix.size();
  while (k < name.size() && name[k] >= '0' && name[k] <= '9') ++k;
  if (k - prefix.size() < 5) return false;  // snap_{:05d}: never fewer digits
  const std::string rest = name.substr(k);
  return rest == ".vtp" || rest == "_body.vtp" || rest == "_walls.vtp" || rest == ".csv";
}

std::vector<std::string> remove_previous_run_files(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    // symlink_status: a link named like a snapshot is not a file fvpm wrote (it renames regular files).
    if (is_previous_run_file(name) && fs::is_regular_file(it->symlink_status())) names.push_back(name);
  }
  if (ec) throw IoError(fmt::format("output folder '{}': cannot list: {}", dir.string(), ec.message()));
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {  // listed first: no removal while the folder is read
    std::error_code rm;
    if (!fs::remove(dir / name, rm) && rm)
      throw IoError(fmt::format("cannot remove '{}' of a previous run: {}", (dir / name).string(), rm.message()));
  }
  return names;
}

CsvTable::CsvTable(const std::vector<std::string>& real_columns) {
  for (const auto& c : real_columns) column(c);
}

CsvTable& CsvTable::column(const std::string& name, Kind kind) {
  if (!data_.empty()) throw std::logic_error("CsvTable: add columns before rows");
  names_.push_back(name);
  kinds_.push_back(kind);
  return *this;
}

CsvTable& CsvTable::comment(const std::string& line) {
  comments_.push_back(line);
  return *this;
}

CsvTable& CsvTable::footer(const std::string& line) {
  footers_.push_back(line);
  return *this;
}

void CsvTable::row(const std::vector<double>& values) {
  if (values.size() != names_.size())
    throw std::invalid_argument(fmt::format("CsvTable: row has {} values, table has {} columns", values.size(),
                                            names_.size()));
  for (std::size_t c = 0; c < values.size(); ++c)
    if (kinds_[c] == Kind::integer && std::trunc(values[c]) != values[c])
      throw std::invalid_argument(fmt::format("CsvTable: column '{}' is integer, got {}", names_[c], values[c]));
  data_.insert(data_.end(), values.begin(), values.end());
}

std::string CsvTable::head() const {
  std::string out;
  for (const auto& c : comments_) out += "# " + c + "\n";
  for (std::size_t c = 0; c < names_.size(); ++c) out += (c ? "," : "") + names_[c];
  return out + "\n";
}

std::string CsvTable::format_row(const std::vector<double>& values) const {
  std::string out;
  for (std::size_t c = 0; c < values.size(); ++c) {
    if (c) out += ',';
    if (c < kinds_.size() && kinds_[c] == Kind::integer)
      out += fmt::format("{}", static_cast<long long>(values[c]));
    else
      out += fmt::format("{:.17g}", values[c]);
  }
  return out + "\n";
}

std::string CsvTable::str() const {
  std::string out = head();
  const std::size_t n = names_.size();
  std::vector<double> r(n);
  for (std::size_t k = 0; k < rows(); ++k) {
    std::copy(data_.begin() + static_cast<std::ptrdiff_t>(k * n),
              data_.begin() + static_cast<std::ptrdiff_t>((k + 1) * n), r.begin());
    out += format_row(r);
  }
  for (const auto& f : footers_) out += "# " + f + "\n";
  return out;
}

}  // namespace fvpm
