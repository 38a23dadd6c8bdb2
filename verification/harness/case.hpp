#pragma once
// A verification case is one function registered under a name (verification/cases/<name>/<name>.cpp).
// It writes its data first (so a failing case still gets its report), then states gates.
// Every gate's operator, threshold, reason and source live in verification/cases/<name>/gates.toml
// (a study, FVPM_STUDY: in the gates.toml of the folder it registers with):
//   [gate.<gate_name>]
//   op = "<="            # one of <=, <, >=, >, ==
//   threshold = 1e-12
//   why = "one-line reason for the number"
//   source = "where the number comes from"
// A gate starts as FAIL; NaN fails; a gate missing from the reference file is an error.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fvpm::verify {

// quick: minutes, in `make test`; full: paper resolutions, `make verify`; regime: full plus the
// studies, long sweeps that map a whole parameter space (`make regime`).
enum class Tier { quick, full, regime };
const char* tier_name(Tier tier);

struct GateResult {
  std::string case_name, gate, op, why, source;
  double value = 0.0, threshold = 0.0;
  bool pass = false;
};

class Executor;

class CaseContext {
 public:
  // `executor`: where the case's solver processes run (fvpm_verify's --executor options); none: a
  // local one with the defaults.
  CaseContext(std::string case_name, Tier tier, std::filesystem::path out_dir,
              std::filesystem::path reference_file, Executor* executor = nullptr);
  const std::string& name() const { return name_; }
  Tier tier() const { return tier_; }
  bool quick() const { return tier_ == Tier::quick; }
  bool regime() const { return tier_ == Tier::regime; }
  // Runs the case's solver processes (harness/executor.hpp).
  Executor& executor() const;
  // The folder of stored reference data (the source tree's reference/): measured tables a case's
  // gates compare with.
  static std::filesystem::path reference_dir();
  // Folder for this case's data files: <out>/<case>/ (created).
  const std::filesystem::path& data_dir() const { return data_dir_; }
  // Evaluate gate `gate_name` (looked up in the reference file) on `value`; returns pass.
  bool gate(const std::string& gate_name, double value);
  // A number stored in verification/cases/<case>/gates.toml under [reference] (analytic or published values).
  double reference_value(const std::string& key) const;
  // The threshold of gate `gate_name`, for a case that places a run at the edge of a gate's band.
  double gate_threshold(const std::string& gate_name) const;
  const std::vector<GateResult>& results() const { return results_; }
  // Record a failure that prevented gates from being evaluated (e.g. an exception).
  void fail(const std::string& gate_name, const std::string& why);

 private:
  std::string name_;
  Tier tier_;
  Executor* executor_;
  std::filesystem::path data_dir_, reference_file_;
  std::vector<GateResult> results_;
};

using CaseFunction = std::function<void(CaseContext&)>;

// A verification case runs in every tier, its gates in <cases folder>/<name>/gates.toml. A study
// (only_tier set) runs in that tier alone, and `folder` holds its gates.toml.
struct CaseInfo {
  std::string name, description;
  CaseFunction run;
  std::optional<Tier> only_tier;
  std::filesystem::path folder;
};

std::vector<CaseInfo>& case_registry();

struct CaseRegistrar {
  CaseRegistrar(const char* name, const char* description, CaseFunction fn, std::optional<Tier> only_tier = {},
                std::filesystem::path folder = {});
};

#define FVPM_CASE_CAT2(a, b) a##b
#define FVPM_CASE_CAT(a, b) FVPM_CASE_CAT2(a, b)
// FVPM_CASE(beta_closure, "one-line description") { ... body using ctx ... }
#define FVPM_CASE(NAME, DESCRIPTION)                                                       \
  static void FVPM_CASE_CAT(fvpm_case_, NAME)(::fvpm::verify::CaseContext & ctx);          \
  static ::fvpm::verify::CaseRegistrar FVPM_CASE_CAT(fvpm_case_reg_, NAME)(                \
      #NAME, DESCRIPTION, &FVPM_CASE_CAT(fvpm_case_, NAME));                               \
  static void FVPM_CASE_CAT(fvpm_case_, NAME)(::fvpm::verify::CaseContext & ctx)
// FVPM_STUDY(name, Tier::regime, "folder of its gates.toml", "one-line description") { ... }: a case
// that runs only in that tier.
#define FVPM_STUDY(NAME, TIER, FOLDER, DESCRIPTION)                                        \
  static void FVPM_CASE_CAT(fvpm_case_, NAME)(::fvpm::verify::CaseContext & ctx);          \
  static ::fvpm::verify::CaseRegistrar FVPM_CASE_CAT(fvpm_case_reg_, NAME)(                \
      #NAME, DESCRIPTION, &FVPM_CASE_CAT(fvpm_case_, NAME), ::fvpm::verify::TIER, FOLDER); \
  static void FVPM_CASE_CAT(fvpm_case_, NAME)(::fvpm::verify::CaseContext & ctx)

}  // namespace fvpm::verify
