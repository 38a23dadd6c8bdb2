// CSV particle clouds.
#include "fvpm/cloud_io.hpp"

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>

#include <fmt/format.h>

#include "fvpm/input_file.hpp"

namespace fvpm {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string::npos ? comma : comma - start)));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

bool skip(const std::string& t) { return t.empty() || t.front() == '#'; }

}  // namespace

CsvColumns read_csv_columns(std::istream& in, const std::string& src, const std::vector<std::string>& wanted) {
  std::vector<std::size_t> col(wanted.size());
  std::size_t ncols = 0;
  bool have_header = false;
  CsvColumns c(wanted.size());
  std::string line;
  for (std::size_t lineno = 1; std::getline(in, line); ++lineno) {
    const std::string t = trim(line);
    if (skip(t)) continue;
    auto f = split(t);
    if (!have_header) {
      for (auto& name : f)
        if (name.size() >= 2 && name.front() == '"' && name.back() == '"') name = name.substr(1, name.size() - 2);
      for (std::size_t w = 0; w < wanted.size(); ++w) {
        std::size_t found = f.size();
        for (std::size_t k = 0; k < f.size(); ++k) {
          if (f[k] != wanted[w]) continue;
          if (found != f.size())
            throw CloudError(fmt::format("{}:{}: column '{}' appears twice in the header", src, lineno, wanted[w]));
          found = k;
        }
        if (found == f.size())
          throw CloudError(fmt::format("{}:{}: missing column '{}' (header: {})", src, lineno, wanted[w], t));
        col[w] = found;
      }
      ncols = f.size();
      have_header = true;
      continue;
    }
    if (f.size() != ncols)
      throw CloudError(fmt::format("{}:{}: {} fields, the header has {}", src, lineno, f.size(), ncols));
    for (std::size_t w = 0; w < wanted.size(); ++w) {
      const std::string& s = f[col[w]];
      const char* first = s.data() + (!s.empty() && s.front() == '+' ? 1 : 0);  // from_chars has no '+'
      const char* last = s.data() + s.size();
      double v = 0;
      const auto r = std::from_chars(first, last, v);
      if (first == last || r.ec != std::errc() || r.ptr != last)
        throw CloudError(fmt::format("{}:{}: column '{}' = '{}': not a number", src, lineno, wanted[w], s));
      // Within 1e100 every square and product the geometry forms stays finite.
      if (!std::isfinite(v) || std::abs(v) > 1e100)
        throw CloudError(fmt::format("{}:{}: column '{}' = {}: must be finite and within +-1e100", src, lineno, wanted[w], s));
      if (wanted[w] == "R" && !(v > 0))
        throw CloudError(fmt::format("{}:{}: column 'R' = {}: must be > 0", src, lineno, s));
      c[w].push_back(v);
    }
  }
  if (in.bad()) throw IoError(fmt::format("{}: read error", src));
  std::string names;
  for (const auto& w : wanted) names += (names.empty() ? "" : ",") + w;
  if (!have_header) throw CloudError(fmt::format("{}: no header line (expected columns {})", src, names));
  if (c.empty() || c[0].empty()) throw CloudError(fmt::format("{}: no particles after the header", src));
  return c;
}

Cloud read_cloud_csv(std::istream& in, const std::string& src) {
  CsvColumns c = read_csv_columns(in, src, {"x", "y", "R"});
  return Cloud{std::move(c[0]), std::move(c[1]), std::move(c[2])};
}

CsvColumns load_csv_columns(const std::filesystem::path& path, const std::vector<std::string>& wanted) {
  std::ifstream in = open_input_file(path, csv_file_limit, "CSV file");
  return read_csv_columns(in, path.string(), wanted);
}

Cloud load_cloud_csv(const std::filesystem::path& path) {
  std::ifstream in = open_input_file(path, csv_file_limit, "cloud file");
  return read_cloud_csv(in, path.string());
}

}  // namespace fvpm
