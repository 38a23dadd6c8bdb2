#pragma once
// Probes: the measurements of particular cases (a drop's Rayleigh period, its capillary scales and
// Laplace pressure, a contact angle, a body's float/sink outcome), each enabled and parameterised
// by its own [probe.NAME] scene section (docs/scenes.md). The run loop (simulation.cpp) calls the
// enabled probes at fixed points of a step and knows none of them. A probe adds columns to the
// history rows (history.csv), entries to summary.json, may end the run once it has decided, and
// keeps in the checkpoint what it carries from one step to the next, so a restart is bit-identical.
#include <initializer_list>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "fvpm/diagnostics.hpp"
#include "fvpm/run_state.hpp"
#include "fvpm/scene.hpp"

namespace fvpm {

// One history column of a probe. It stands after the column `after`, a generic one or an earlier
// probe column (history.csv keeps a quantity beside the one it scales). A non-empty `progress`
// label shows its value on the status line and in `fvpm run`'s closing line.
struct ProbeColumn {
  std::string name;
  std::string after;
  std::string progress = {};
};

// Columns that stand one after the other, the first after `after`.
std::vector<ProbeColumn> chained_columns(const std::string& after, std::initializer_list<const char*> names);

// The state a probe sees at the top of a step, with its stage-1 geometry and primitives.
struct ProbeView {
  const ParticleState& s;
  const StageWork& w;
  double t;  // [s]
};

class Probe {
 public:
  virtual ~Probe() = default;
  // NAME of its [probe.NAME] section; also names its state in the checkpoint.
  virtual std::string name() const = 0;
  virtual std::vector<ProbeColumn> columns() const { return {}; }
  // '#' lines for history.csv on its columns.
  virtual std::vector<std::string> notes() const { return {}; }
  // At step 0, with that state's diagnostics.
  virtual void start(const ProbeView&, const Diagnostics&) {}
  // Every step, before its outputs: true once the probe has decided and the run ends here.
  virtual bool decided(const ProbeView&) { return false; }
  // Its columns' values at a history row, appended in column order.
  virtual void observe(const ProbeView&, const Diagnostics&, std::vector<double>& values) = 0;
  // At the last step of a run that reached run.t_end, when no probe decided before.
  virtual void at_end(const ProbeView&) {}
  // Once decided(): the run's stop_reason ("body floats"); empty before.
  virtual std::string decision() const { return {}; }
  // Its summary.json entries, from the last history row (`own`: its columns' values there).
  virtual void summarise(nlohmann::json& summary, const HistoryRow& last, std::span<const double> own) const = 0;
  // What it carries between steps, for the checkpoint, and back.
  virtual std::vector<double> saved() const { return {}; }
  virtual void restore(const std::vector<double>&) {}
};

// The probes a scene enables, in the order of its [probe.*] sections (scene_keys.cpp). The
// configuration is the run's (with the hydrostatic datum of its initial particles).
std::vector<std::shared_ptr<Probe>> make_probes(const Scene& scene, const PhysicsConfig& cfg);

// The enabled probes of one run, called together.
class ProbeSet {
 public:
  ProbeSet(const Scene& scene, const PhysicsConfig& cfg) : probes_(make_probes(scene, cfg)) {}
  std::vector<ProbeColumn> columns() const;
  std::vector<std::string> column_names() const;
  std::vector<std::string> notes() const;
  void start(const ProbeView& v, const Diagnostics& d);
  bool decided(const ProbeView& v);
  std::vector<double> observe(const ProbeView& v, const Diagnostics& d);
  void at_end(const ProbeView& v);
  std::string decision() const;
  // (label, value) of the progress columns of a row's probe values.
  std::vector<std::pair<std::string, double>> progress(const std::vector<double>& values) const;
  std::vector<ProbeState> saved() const;
  // A checkpoint's probe states: one per probe, by name, else CheckpointError naming `source`.
  void restore(const std::vector<ProbeState>& states, const std::string& source);
  std::vector<std::shared_ptr<const Probe>> results() const { return {probes_.begin(), probes_.end()}; }

 private:
  std::vector<std::shared_ptr<Probe>> probes_;
};

// Every probe's summary.json entries, from the run's last history row.
void add_probe_summaries(const std::vector<std::shared_ptr<const Probe>>& probes, const HistoryRow& last,
                         nlohmann::json& summary);
// (label, value) of the progress columns at the run's last history row.
std::vector<std::pair<std::string, double>> final_progress(const RunResult& res);

// The run's probe of type P, or null when the scene did not enable it.
template <class P>
const P* find_probe(const RunResult& r) {
  for (const auto& p : r.probes)
    if (const auto* q = dynamic_cast<const P*>(p.get())) return q;
  return nullptr;
}

// As find_probe, but a run without it is an error (std::invalid_argument naming the section).
template <class P>
const P& require_probe(const RunResult& r, const char* section) {
  const P* p = find_probe<P>(r);
  if (!p) throw std::invalid_argument(std::string("the run has no ") + section + ": enable it in the scene");
  return *p;
}

}  // namespace fvpm
