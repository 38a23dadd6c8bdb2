#pragma once
// Particle clouds from CSV: a header row naming the columns (any order, extra columns ignored,
// '#' comment lines and blank lines skipped), then one particle a row. Reads what
// `fvpm geometry` writes, so its output can be fed back.
#include <filesystem>
#include <istream>
#include <string>
#include <vector>

#include "fvpm/errors.hpp"

namespace fvpm {

// Bad content: one line, "SOURCE:LINE: ...". (A file that cannot be read throws IoError.)
struct CloudError : InputError {
  using InputError::InputError;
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
// Throws IoError if the file cannot be read, CloudError if its content is bad.
Cloud load_cloud_csv(const std::filesystem::path& path);

}  // namespace fvpm
