#pragma once
// What a run writes: the snapshot, history and final tables, summary.json, the progress line and
// the timer table. Internal to run_simulation (simulation.cpp), which decides when.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fvpm/output.hpp"
#include "fvpm/physics.hpp"
#include "fvpm/run_info.hpp"
#include "fvpm/simulation.hpp"

namespace fvpm::detail {

// The real particles' pressure, density, volume, free-surface flag and velocity as VTK points.
std::string snapshot_vtp(const ParticleState& s, const StageWork& w);

// history.csv: one row per HistoryRow; the contact-angle and body columns only when asked for.
CsvTable history_table(const std::vector<HistoryRow>& rows, const std::vector<std::string>& provenance,
                       bool contact, bool body);

// final.csv (and the CSV snapshots): one row per particle.
CsvTable final_table(const ParticleState& s, const StageWork& w, const std::vector<std::string>& provenance);

// A CSV snapshot: final.csv's table at `time`, with the discs' centres in '#' lines.
CsvTable csv_snapshot(const ParticleState& s, const StageWork& w, const Solids& solids,
                      const std::vector<std::string>& provenance, double time);

// What summary.json reports besides the RunResult.
struct SummarySource {
  const Scene& scene;
  const RunInfo& info;
  const PhysicsConfig& cfg;  // for the hydrostatic datum, with gravity
  int particles;
  bool solids;                           // walls or a body: report the smallest wall distance
  const HistoryRow* body;                // the last history row when the scene has a [body]; else null
  const std::filesystem::path& restart;  // the checkpoint the run continued from; empty: none
};

nlohmann::json summary_json(const SummarySource& src, const RunResult& res);

// The progress line on stderr: every update on a terminal, else every tenth of t_end.
class Progress {
 public:
  Progress(bool quiet, double t_end);
  void update(long step, double t, double dt, DtLimiter lim, double KE_star, double umax, double wall, long psteps);
  void done();

 private:
  bool quiet_, tty_;
  double t_end_, next_ = 0.0;
};

// The per-phase wall-time table on stderr.
void print_timers(const PhaseTimers& t, double wall);

}  // namespace fvpm::detail
