#pragma once
// Data files for gnuplot (verification/cases/<case>/figures.gp reads them from <out>/<case>/):
//   # comment lines (provenance, parameters)
//   # col1 col2 ...            (column names; gnuplot skips '#' lines, scripts use column numbers)
//   rows, whitespace separated, every number printed with %.17g (round-trips exactly)
// Files are written to a temporary name beside <path> and renamed, so a reader never sees a half-written table.
// Column names must not contain whitespace; every row must have one value per column
// (std::invalid_argument otherwise). Parent folders are created.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace fvpm::verify {

using Rows = std::vector<std::vector<double>>;

void write_table(const std::filesystem::path& path, const std::vector<std::string>& columns,
                 const Rows& rows, const std::vector<std::string>& comments = {});

// Several data sets in one file, separated by two blank lines: gnuplot addresses them with
// `index 0`, `index 1`, ... or, when block_names is given, `index 'name'` (each block is
// preceded by a `# name` line; gnuplot picks the first comment containing the string, so make
// names distinct, not substrings of each other or of the comments). block_names is empty or has
// one name per block.
void write_blocks(const std::filesystem::path& path, const std::vector<std::string>& columns,
                  const std::vector<Rows>& blocks, const std::vector<std::string>& comments = {},
                  const std::vector<std::string>& block_names = {});

// The records of a comma-separated reference table (reference/*.csv): '#' lines are comments, the
// first other line names the columns. Throws std::runtime_error naming the file and line of a
// record with the wrong number of fields, or when the file cannot be read.
using Record = std::map<std::string, std::string>;
std::vector<Record> read_csv_records(const std::filesystem::path& path);

}  // namespace fvpm::verify
