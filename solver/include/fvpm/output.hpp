#pragma once
// Output files: atomic writes (a crash never leaves a half-written file under the real name),
// output folder checks, and CSV tables with '#' provenance lines that gnuplot and pandas read.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace fvpm {

// A temporary name beside `path`, unique to this process and call (path.tmp.PID.N), so writers
// side by side never share one.
std::filesystem::path temporary_name(const std::filesystem::path& path);

// Writes content to a temporary_name in the same folder, flushes and checks it, then renames it over
// `path`. On failure removes the tmp file and throws std::runtime_error naming the path and the
// OS error.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

// Creates the folder (and parents) if needed and checks a file can be created in it; throws
// std::runtime_error with a one-line message naming the folder otherwise, or when it is a symbolic
// link or not a folder (a FIFO, a device).
void ensure_output_dir(const std::filesystem::path& dir);

// A file a previous fvpm run wrote into its output folder that a new run may leave behind, not
// overwrite: a snapshot (snap_NNNNN.vtp, snap_NNNNN_body.vtp, snap_NNNNN_walls.vtp,
// snap_NNNNN.csv; five or more digits), run.pvd, unstable.vtp, checkpoint.bin. By name only.
bool is_previous_run_file(const std::string& name);

// Removes from `dir` the regular files is_previous_run_file names, never a link, a folder or
// any other file, and returns their names, sorted. For a fresh run into a used folder: without
// it, a run with fewer snapshots leaves the old run's later ones beside its own. Throws
// std::runtime_error naming the file it cannot remove.
std::vector<std::string> remove_previous_run_files(const std::filesystem::path& dir);

// A CSV table: '#' comment lines, one header row, then rows of numbers (%.17g, so values read
// back bit for bit; integer columns are written without a decimal point), then optional
// trailing '#' lines (totals and checks that belong after the data).
class CsvTable {
 public:
  enum class Kind { real, integer };

  CsvTable() = default;
  explicit CsvTable(const std::vector<std::string>& real_columns);

  // Builders; return *this so a table reads as one statement.
  CsvTable& column(const std::string& name, Kind kind = Kind::real);
  CsvTable& comment(const std::string& line);  // written as "# line", before the header
  CsvTable& footer(const std::string& line);   // written as "# line", after the rows

  // One value per column, in column order; integer columns take integral doubles (exact to
  // 2^53). Throws std::invalid_argument on a size mismatch or a non-integral integer value.
  void row(const std::vector<double>& values);

  std::size_t columns() const { return names_.size(); }
  std::size_t rows() const { return names_.empty() ? 0 : data_.size() / names_.size(); }
  const std::vector<std::string>& names() const { return names_; }

  std::string head() const;                                    // comments + header row
  std::string format_row(const std::vector<double>& values) const;  // one line, for streaming
  std::string str() const;                                     // the whole file

 private:
  std::vector<std::string> names_;
  std::vector<Kind> kinds_;
  std::vector<std::string> comments_, footers_;
  std::vector<double> data_;  // row-major
};

}  // namespace fvpm
