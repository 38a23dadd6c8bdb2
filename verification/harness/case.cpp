// CaseContext: gates are evaluated against verification/cases/<case>/gates.toml, never against numbers in code,
// so every tolerance is reviewable in one place with its reason and source.
#include "harness/case.hpp"

#include <memory>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <fmt/core.h>
#include <toml++/toml.h>

#include "harness/executor.hpp"

namespace fvpm::verify {

namespace {

// Parsed on each call: reference files are a few lines and gates are few, and parsing late means a
// case always writes its data before a broken reference file can stop it.
toml::table load_reference(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file))
    throw std::runtime_error(fmt::format("reference file {} does not exist", file.string()));
  try {
    return toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(fmt::format("{}: TOML parse error: {}", file.string(), e.what()));
  }
}

std::string required_string(const toml::table& t, const std::string& key, const std::string& where) {
  const auto v = t[key].value<std::string>();
  if (!v || v->empty()) throw std::runtime_error(fmt::format("{}: missing or empty string '{}'", where, key));
  return *v;
}

bool compare(double value, const std::string& op, double threshold) {
  if (op == "<=") return value <= threshold;
  if (op == "<") return value < threshold;
  if (op == ">=") return value >= threshold;
  if (op == ">") return value > threshold;
  return value == threshold;  // "==" (validated by the caller)
}

}  // namespace

CaseContext::CaseContext(std::string case_name, Tier tier, std::filesystem::path out_dir,
                         std::filesystem::path reference_file, Executor* executor)
    : name_(std::move(case_name)),
      tier_(tier),
      executor_(executor),
      data_dir_(std::move(out_dir) / name_),
      reference_file_(std::move(reference_file)) {
  std::filesystem::create_directories(data_dir_);
}

std::filesystem::path CaseContext::reference_dir() { return FVPM_SOURCE_DIR "/reference"; }

Executor& CaseContext::executor() const {
  static const std::unique_ptr<Executor> local = make_executor({});
  return executor_ ? *executor_ : *local;
}

bool CaseContext::gate(const std::string& gate_name, double value) {
  for (const auto& r : results_)
    if (r.gate == gate_name)
      throw std::runtime_error(fmt::format("case {}: gate '{}' evaluated twice", name_, gate_name));

  const toml::table ref = load_reference(reference_file_);
  const std::string where = fmt::format("{} [gate.{}]", reference_file_.string(), gate_name);
  const toml::table* entry = ref["gate"][gate_name].as_table();
  if (!entry) throw std::runtime_error(fmt::format("{}: no such gate entry", where));

  GateResult r;
  r.case_name = name_;
  r.gate = gate_name;
  r.value = value;
  r.op = required_string(*entry, "op", where);
  if (r.op != "<=" && r.op != "<" && r.op != ">=" && r.op != ">" && r.op != "==")
    throw std::runtime_error(fmt::format("{}: op '{}' is not one of <=, <, >=, >, ==", where, r.op));
  const auto threshold = (*entry)["threshold"].value<double>();  // integers convert too
  if (!threshold) throw std::runtime_error(fmt::format("{}: missing numeric 'threshold'", where));
  r.threshold = *threshold;
  r.why = required_string(*entry, "why", where);
  r.source = required_string(*entry, "source", where);
  // A gate starts as FAIL; a non-finite value never passes, whatever the operator.
  r.pass = std::isfinite(value) && compare(value, r.op, r.threshold);

  // "{}" prints the shortest round-trip form, so "==" gates show every digit that matters.
  fmt::print("{} {} {} = {} (required {} {})\n", r.pass ? "PASS" : "FAIL", name_, gate_name,
             value, r.op, r.threshold);
  std::fflush(stdout);
  results_.push_back(r);
  return r.pass;
}

double CaseContext::reference_value(const std::string& key) const {
  const toml::table ref = load_reference(reference_file_);
  const auto v = ref["reference"][key].value<double>();
  if (!v)
    throw std::runtime_error(
        fmt::format("{}: no number [reference].{}", reference_file_.string(), key));
  return *v;
}

double CaseContext::gate_threshold(const std::string& gate_name) const {
  const toml::table ref = load_reference(reference_file_);
  const auto v = ref["gate"][gate_name]["threshold"].value<double>();
  if (!v)
    throw std::runtime_error(
        fmt::format("{} [gate.{}]: missing numeric 'threshold'", reference_file_.string(), gate_name));
  return *v;
}

void CaseContext::fail(const std::string& gate_name, const std::string& why) {
  GateResult r;
  r.case_name = name_;
  r.gate = gate_name;
  r.why = why;
  r.source = "harness";
  r.value = r.threshold = std::numeric_limits<double>::quiet_NaN();
  r.pass = false;
  fmt::print("FAIL {} {}: {}\n", name_, gate_name, why);
  std::fflush(stdout);
  results_.push_back(r);
}

std::vector<CaseInfo>& case_registry() {
  // Function-local static: cases register from static initialisers in other translation units.
  static std::vector<CaseInfo> registry;
  return registry;
}

CaseRegistrar::CaseRegistrar(const char* name, const char* description, CaseFunction fn, std::optional<Tier> only_tier,
                             std::filesystem::path folder) {
  case_registry().push_back({name, description, std::move(fn), only_tier, std::move(folder)});
}

const char* tier_name(Tier tier) {
  switch (tier) {
    case Tier::quick: return "quick";
    case Tier::full: return "full";
    case Tier::regime: return "regime";
  }
  return "?";
}

}  // namespace fvpm::verify
