#pragma once
// Data files for gnuplot (reports/<case>.gp reads them from <out>/<case>/):
//   # comment lines (provenance, parameters)
//   # col1 col2 ...            (column names; gnuplot skips '#' lines, scripts use column numbers)
//   rows, whitespace separated, every number printed with %.17g (round-trips exactly)
// Files are written to <path>.tmp and renamed, so a reader never sees a half-written table.
// Column names must not contain whitespace; every row must have one value per column
// (std::invalid_argument otherwise). Parent folders are created.
#include <filesystem>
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

}  // namespace fvpm::verify
