#pragma once
// What a run writes: the snapshot, history and final tables, summary.json, the progress line and
// the timer table. Internal to run_simulation (simulation.cpp), which decides when.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fvpm/output.hpp"
#include "fvpm/physics.hpp"
#include "fvpm/probe.hpp"
#include "fvpm/run_info.hpp"
#include "fvpm/run_state.hpp"
#include "fvpm/scene.hpp"
#include "fvpm/vtk.hpp"

namespace fvpm::detail {

// A snapshot's files (docs/paraview.md), each with the time [s] and step in its field data:
// the real particles as VTK points with their arrays; the discs of `solids` at their positions in
// s.body, each a closed polyline; the walls as segments clipped to the region around the fluid.
std::string snapshot_vtp(const ParticleState& s, const StageWork& w, long step, double time);
std::string body_vtp(const ParticleState& s, const Solids& solids, long step, double time);
std::string walls_vtp(const ParticleState& s, const Solids& solids, long step, double time);

// The file of a snapshot's other part: "snap_00003.vtp", "body" -> "snap_00003_body.vtp".
std::string part_file(const std::string& particles_file, const std::string& part);

// run.pvd's entries: each snapshot's particles (part 0), and for a snap_NNNNN.vtp its body
// (part 1) and walls (part 2) files when the scene has them.
std::vector<PvdEntry> pvd_entries(const std::vector<std::pair<double, std::string>>& snapshots, bool body,
                                  bool walls);

// The Mach number above which the weakly compressible model is out of its range: density
// varies by ~M^2 (1% at 0.1).
constexpr double mach_bound = 0.1;

// The one-line warning for a run whose Mach number `mach` (at time t, with sound speed c0)
// passed mach_bound: the key to raise and the value that would bring it back within.
std::string mach_warning(double mach, double t, long step, double c0);

// history.csv: one row per HistoryRow; the body columns only when asked for, the probes' columns
// (HistoryRow::probe, described by probe_columns) each after its ProbeColumn::after, then their
// notes as '#' lines.
CsvTable history_table(const std::vector<HistoryRow>& rows, const std::vector<std::string>& provenance,
                       const std::vector<ProbeColumn>& probe_columns, const std::vector<std::string>& probe_notes,
                       bool body);

// final.csv (and the CSV snapshots): one row per particle.
CsvTable final_table(const ParticleState& s, const StageWork& w, const std::vector<std::string>& provenance);

// A CSV snapshot: final.csv's table at `time`, with the discs' centres in '#' lines.
CsvTable csv_snapshot(const ParticleState& s, const StageWork& w, const Solids& solids,
                      const std::vector<std::string>& provenance, double time);

// What summary.json reports besides the RunResult (whose probes add their entries).
struct SummarySource {
  const Scene& scene;
  const RunInfo& info;
  const PhysicsConfig& cfg;  // for the hydrostatic datum, with gravity
  int particles;
  bool solids;                           // walls or a body: report the smallest wall distance
  const HistoryRow& last;                // the last history row
  bool body;                             // the scene has a [body]
  const std::filesystem::path& restart;  // the checkpoint the run continued from; empty: none
};

nlohmann::json summary_json(const SummarySource& src, const RunResult& res);

// The progress line on stderr: every update on a terminal, else every tenth of t_end.
class Progress {
 public:
  Progress(bool quiet, double t_end);
  // probes: the (label, value) pairs of the probes' progress columns.
  void update(long step, double t, double dt, DtLimiter lim, const std::vector<std::pair<std::string, double>>& probes,
              double umax, double wall, long psteps);
  void done();
  // Before another line on stderr: ends a status line being rewritten in place.
  void break_line();

 private:
  bool quiet_, tty_;
  bool open_ = false;  // a status line is on the terminal without its newline
  double t_end_, next_ = 0.0;
};

// The per-phase wall-time table on stderr.
void print_timers(const PhaseTimers& t, double wall);

}  // namespace fvpm::detail
