// Resume bookkeeping of run folders (run_resume.hpp).
#include "harness/run_resume.hpp"

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "fvpm/checkpoint.hpp"
#include "fvpm/output.hpp"
#include "fvpm/run_info.hpp"
#include "fvpm/scene.hpp"

namespace fvpm::verify {

namespace {
namespace fs = std::filesystem;
constexpr const char* key_file = "resume.key";
constexpr const char* status_file = "exit_status";

std::string read_all(const fs::path& p) {
  std::ifstream f(p);
  if (!f) return {};
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}
// The step of a folder's checkpoint; -1 when it has none or it cannot be read (a damaged copy is
// never preferred).
long checkpoint_step(const fs::path& dir) {
  try {
    return fs::exists(dir / "checkpoint.bin") ? load_checkpoint(dir / "checkpoint.bin").run.step : -1;
  } catch (const CheckpointError&) {
    return -1;
  }
}
// The value of the key's "source_hash: " line; empty without one.
std::string source_hash_of(const std::string& key) {
  static const std::regex line("(^|\\n)source_hash: ([^\\n]*)");
  std::smatch m;
  return std::regex_search(key, m, line) ? m[2].str() : std::string();
}
}  // namespace

bool EquivalentSources::equivalent(const std::string& a, const std::string& b) const {
  if (a == b) return true;
  std::vector<std::string> reached{a};  // everything equivalent to a, grown until it stops
  for (std::size_t k = 0; k < reached.size(); ++k)
    for (const auto& [p, q] : pairs_) {
      const std::string* next = p == reached[k] ? &q : q == reached[k] ? &p : nullptr;
      if (!next || std::find(reached.begin(), reached.end(), *next) != reached.end()) continue;
      if (*next == b) return true;
      reached.push_back(*next);
    }
  return false;
}

EquivalentSources load_equivalent_sources(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return {};
  static const std::regex entry("\\s*([0-9a-f]{16})\\s+([0-9a-f]{16})(\\s.*)?");
  std::vector<std::pair<std::string, std::string>> pairs;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    if (text.find_first_not_of(" \t") == std::string::npos || text[text.find_first_not_of(" \t")] == '#') continue;
    std::smatch m;
    if (!std::regex_match(text, m, entry))
      throw std::runtime_error(fmt::format("{}:{}: '{}': expected two 16-digit source hashes, then the evidence",
                                           file.string(), line, text));
    pairs.emplace_back(m[1].str(), m[2].str());
  }
  return EquivalentSources(std::move(pairs));
}

bool same_run(const std::string& stored, const std::string& key, const EquivalentSources& eq) {
  if (stored == key) return true;
  const std::string a = source_hash_of(stored), b = source_hash_of(key);
  if (a.empty() || b.empty() || !eq.equivalent(a, b)) return false;
  std::string renamed = stored;
  renamed.replace(renamed.find("source_hash: " + a) + 13, a.size(), b);
  return renamed == key;
}

std::string resume_key(const Scene& scene) {
  const RunInfo i = run_info();
  return fmt::format("scene_hash: {}\nsource_hash: {}\ncompiler: {}\nflags: {}\nbuild_type: {}\n",
                     hash_hex(scene.scene_hash()), i.source_hash, i.compiler, i.flags, i.build_type);
}

ResumeAction resume_action(const fs::path& dir, const std::string& key, const EquivalentSources& eq) {
  if (!same_run(read_all(dir / key_file), key, eq)) return ResumeAction::fresh;
  if (read_all(dir / status_file) == "0\n") return ResumeAction::reuse;
  return fs::exists(dir / "checkpoint.bin") ? ResumeAction::restart : ResumeAction::fresh;
}

void mark_run_started(const fs::path& dir, const std::string& key, ResumeAction action) {
  fs::remove(dir / status_file);
  if (action == ResumeAction::fresh) fs::remove(dir / "checkpoint.bin");
  write_file_atomic(dir / key_file, key);
}

void mark_run_ended(const fs::path& dir, int exit_status) {
  write_file_atomic(dir / status_file, fmt::format("{}\n", exit_status));
}

bool seed_from_archive(const fs::path& dir, const fs::path& archived, const std::string& key,
                       const EquivalentSources& eq) {
  const ResumeAction local = resume_action(dir, key, eq), copy = resume_action(archived, key, eq);
  if (local == ResumeAction::reuse || copy == ResumeAction::fresh) return false;
  if (copy == ResumeAction::restart && local == ResumeAction::restart && checkpoint_step(archived) <= checkpoint_step(dir))
    return false;
  if (copy == ResumeAction::restart && checkpoint_step(archived) < 0) return false;
  // Copied beside, then renamed: an interrupted copy never looks like a run folder.
  const fs::path part = dir.string() + ".from_archive";
  fs::remove_all(part);
  fs::create_directories(part);
  fs::copy(archived, part, fs::copy_options::recursive);
  fs::remove_all(dir);
  fs::rename(part, dir);
  return true;
}

}  // namespace fvpm::verify
