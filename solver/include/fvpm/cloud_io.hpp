#pragma once
// Particle clouds from CSV: a header row naming the columns (any order, extra columns ignored,
// '#' comment lines and blank lines skipped), then one particle a row. Reads what
// `fvpm geometry` writes, so its output can be fed back.
#include <filesystem>
#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fvpm {

// Bad content: one line, "SOURCE:LINE: ...". (I/O failures throw plain std::runtime_error.)
struct CloudError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Cloud {
  std::vector<double> x, y, R;  // centres [m] and support radii [m]
  std::size_t size() const { return x.size(); }
};

// Columns x, y, R required; values finite, R > 0; at least one row.
// Columns `wanted` (by header name, any order, extra columns ignored) of a CSV file with a header
// line and optional `#` lines; every value must be a finite number, an R column positive.
using CsvColumns = std::vector<std::vector<double>>;
CsvColumns read_csv_columns(std::istream& in, const std::string& source_name, const std::vector<std::string>& wanted);
CsvColumns load_csv_columns(const std::filesystem::path& path, const std::vector<std::string>& wanted);

Cloud read_cloud_csv(std::istream& in, const std::string& source_name);
// Throws std::runtime_error if the file cannot be read, CloudError if its content is bad.
Cloud load_cloud_csv(const std::filesystem::path& path);

}  // namespace fvpm
