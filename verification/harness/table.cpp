#include "harness/table.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "fvpm/output.hpp"

namespace fvpm::verify {

namespace {

void check_columns(const std::filesystem::path& path, const std::vector<std::string>& columns) {
  if (columns.empty()) throw std::invalid_argument(path.string() + ": no columns");
  for (const auto& c : columns)
    if (c.empty() || c.find_first_of(" \t\n") != std::string::npos)
      throw std::invalid_argument(path.string() + ": bad column name '" + c + "'");
}

void write_rows(std::ostream& f, const Rows& rows) {
  char buf[32];
  for (const auto& row : rows) {
    for (std::size_t k = 0; k < row.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.17g", row[k]);  // C locale: '.' decimal point
      f << (k ? " " : "") << buf;
    }
    f << '\n';
  }
}

void write_file(const std::filesystem::path& path, const std::vector<std::string>& columns,
                const std::vector<Rows>& blocks, const std::vector<std::string>& comments,
                const std::vector<std::string>& block_names) {
  check_columns(path, columns);
  if (!block_names.empty() && block_names.size() != blocks.size())
    throw std::invalid_argument(path.string() + ": block_names must name every block");
  // Validate everything before opening the file, so a bad call leaves nothing behind.
  for (const auto& rows : blocks)
    for (const auto& row : rows)
      if (row.size() != columns.size())
        throw std::invalid_argument(path.string() + ": row has " + std::to_string(row.size()) +
                                    " values for " + std::to_string(columns.size()) + " columns");
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  const std::filesystem::path tmp = temporary_name(path);
  {
    std::ofstream f(tmp);
    for (const auto& c : comments) f << "# " << c << '\n';
    f << '#';
    for (const auto& c : columns) f << ' ' << c;
    f << '\n';
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      if (b) f << "\n\n";  // two blank lines: a new gnuplot data set (index)
      if (!block_names.empty()) f << "# " << block_names[b] << '\n';
      write_rows(f, blocks[b]);
    }
    f.flush();
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

void write_table(const std::filesystem::path& path, const std::vector<std::string>& columns,
                 const Rows& rows, const std::vector<std::string>& comments) {
  write_file(path, columns, {rows}, comments, {});
}

void write_blocks(const std::filesystem::path& path, const std::vector<std::string>& columns,
                  const std::vector<Rows>& blocks, const std::vector<std::string>& comments,
                  const std::vector<std::string>& block_names) {
  write_file(path, columns, blocks, comments, block_names);
}

namespace {
std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> fields(1);
  for (char ch : line)
    if (ch == ',')
      fields.emplace_back();
    else
      fields.back().push_back(ch);
  return fields;
}
}  // namespace

std::vector<Record> read_csv_records(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot be read");
  std::vector<std::string> names;
  std::vector<Record> records;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> fields = split_commas(line);
    if (names.empty()) {
      names = fields;
      continue;
    }
    if (fields.size() != names.size())
      throw std::runtime_error(fmt::format("{}:{}: {} fields for {} columns", path.string(), number, fields.size(), names.size()));
    Record r;
    for (std::size_t k = 0; k < names.size(); ++k) r[names[k]] = fields[k];
    records.push_back(std::move(r));
  }
  return records;
}

}  // namespace fvpm::verify
