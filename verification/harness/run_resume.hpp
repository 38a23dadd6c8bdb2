#pragma once
// Resuming a long tier (fvpm_verify --resume). A case that runs the solver as `fvpm run` processes
// keeps two small files in each run's folder: resume.key (what the folder holds: the resolved
// scene's hash and the solver build, see resume_key) and exit_status (written when the process
// ends). On --resume a folder whose key matches and whose run exited 0 is reused as it stands; one
// whose key matches and that left a checkpoint continues from it; anything else runs afresh.
// Runs are deterministic, and a restart is bit-identical to a run that never stopped, so a resumed
// tier reports the numbers a single pass would.
// A tier longer than one sitting on one machine can also start from an archive of run folders
// (fvpm_verify --seed DIR, DIR/<case>/runs/<run>/; `make regime-archive` writes one and
// verification/archive/README.md says why): an archived folder stands in for the local one when it
// holds the same key and is further along. The key names the scene and the solver build, so a copy
// is taken only where this build would compute the same numbers.
// A refactor of solver/ changes the source hash without changing one number. Such builds are
// named in the archive's equivalent-sources.txt, written only by verification/check-equivalence
// once the new build has rerun archived runs to identical output; a folder whose key differs from
// this build's only in an equivalent source hash counts as this build's.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace fvpm {
struct Scene;
}

namespace fvpm::verify {

enum class ResumeAction { fresh, reuse, restart };

// Pairs of solver source hashes whose builds give bit-identical runs; the relation is symmetric
// and transitive (a chain of refactors).
class EquivalentSources {
 public:
  EquivalentSources() = default;
  explicit EquivalentSources(std::vector<std::pair<std::string, std::string>> pairs) : pairs_(std::move(pairs)) {}
  bool equivalent(const std::string& a, const std::string& b) const;

 private:
  std::vector<std::pair<std::string, std::string>> pairs_;
};
// The pairs of FILE: lines "EARLIER LATER evidence..." ('#' starts a comment); none if it is absent.
// Throws std::runtime_error naming the file and line of a line without two 16-digit hashes.
EquivalentSources load_equivalent_sources(const std::filesystem::path& file);
// Whether a folder's stored key names the run of `key`: equal, or equal but for equivalent source hashes.
bool same_run(const std::string& stored, const std::string& key, const EquivalentSources& eq);

// The scene's hash and this build's solver: source hash, compiler, flags, build type.
std::string resume_key(const Scene& scene);
// What --resume does with the run folder `dir` for a run of `key`.
ResumeAction resume_action(const std::filesystem::path& dir, const std::string& key, const EquivalentSources& eq = {});
// Before a process starts (action fresh or restart): records its key and clears the previous exit
// status; a fresh run also removes an old checkpoint, which a later restart must never pick up.
void mark_run_started(const std::filesystem::path& dir, const std::string& key, ResumeAction action);
// After it ends: the process's exit status (0 = finished).
void mark_run_ended(const std::filesystem::path& dir, int exit_status);
// Before a run of `key` in `dir`: replaces `dir` by a copy of `archived` when the archived folder
// holds the same key and is further along (finished where `dir` is not; or both interrupted and
// its checkpoint is at a later step). Returns whether it copied.
bool seed_from_archive(const std::filesystem::path& dir, const std::filesystem::path& archived, const std::string& key,
                       const EquivalentSources& eq = {});

}  // namespace fvpm::verify
