// The probe registry (make_probes: the one place that knows every probe) and ProbeSet, through
// which the run loop calls the enabled ones.
#include "fvpm/probe.hpp"

#include <fmt/format.h>

#include "fvpm/checkpoint.hpp"
#include "fvpm/probe_at_rest.hpp"
#include "fvpm/probe_body_watch.hpp"
#include "fvpm/probe_capillary_scale.hpp"
#include "fvpm/probe_contact_angle.hpp"
#include "fvpm/probe_laplace_pressure.hpp"
#include "fvpm/probe_rayleigh.hpp"

namespace fvpm {

std::vector<ProbeColumn> chained_columns(const std::string& after, std::initializer_list<const char*> names) {
  std::vector<ProbeColumn> out;
  for (const char* name : names) out.push_back({name, out.empty() ? after : out.back().name});
  return out;
}

std::vector<std::shared_ptr<Probe>> make_probes(const Scene& scene, const PhysicsConfig& cfg) {
  const Scene::Probes& p = scene.probe;
  std::vector<std::shared_ptr<Probe>> out;
  if (p.rayleigh.enabled) out.push_back(std::make_shared<RayleighProbe>(cfg));
  if (p.capillary_scale.enabled) out.push_back(std::make_shared<CapillaryScaleProbe>(scene, cfg));
  if (p.at_rest.enabled) out.push_back(std::make_shared<AtRestProbe>(scene, cfg));
  if (p.laplace_pressure.enabled) out.push_back(std::make_shared<LaplacePressureProbe>(cfg));
  if (p.contact_angle.enabled) out.push_back(std::make_shared<ContactAngleProbe>(scene));
  if (p.body_watch.enabled) out.push_back(std::make_shared<BodyWatchProbe>(scene, cfg));
  return out;
}

namespace {

template <class Probes>
std::vector<ProbeColumn> all_columns(const Probes& probes) {
  std::vector<ProbeColumn> out;
  for (const auto& p : probes)
    for (ProbeColumn& c : p->columns()) out.push_back(std::move(c));
  return out;
}

std::vector<std::pair<std::string, double>> progress_of(const std::vector<ProbeColumn>& columns,
                                                        const std::vector<double>& values) {
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (!columns[k].progress.empty()) out.emplace_back(columns[k].progress, values.at(k));
  return out;
}

}  // namespace

std::vector<ProbeColumn> ProbeSet::columns() const { return all_columns(probes_); }

std::vector<std::string> ProbeSet::column_names() const {
  std::vector<std::string> out;
  for (const ProbeColumn& c : columns()) out.push_back(c.name);
  return out;
}

std::vector<std::string> ProbeSet::notes() const {
  std::vector<std::string> out;
  for (const auto& p : probes_)
    for (std::string& line : p->notes()) out.push_back(std::move(line));
  return out;
}

void ProbeSet::start(const ProbeView& v, const Diagnostics& d) {
  for (const auto& p : probes_) p->start(v, d);
}

// Every probe sees every step, also after another has decided.
bool ProbeSet::decided(const ProbeView& v) {
  bool any = false;
  for (const auto& p : probes_) any = p->decided(v) || any;
  return any;
}

std::vector<double> ProbeSet::observe(const ProbeView& v, const Diagnostics& d) {
  std::vector<double> values;
  for (const auto& p : probes_) {
    const std::size_t before = values.size();
    p->observe(v, d, values);
    if (values.size() - before != p->columns().size())
      throw std::logic_error(fmt::format("probe '{}' gave {} values for {} columns", p->name(), values.size() - before,
                                         p->columns().size()));
  }
  return values;
}

void ProbeSet::at_end(const ProbeView& v) {
  for (const auto& p : probes_) p->at_end(v);
}

std::string ProbeSet::decision() const {
  for (const auto& p : probes_)
    if (std::string d = p->decision(); !d.empty()) return d;
  return "probe";
}

std::vector<std::pair<std::string, double>> ProbeSet::progress(const std::vector<double>& values) const {
  return progress_of(columns(), values);
}

std::vector<ProbeState> ProbeSet::saved() const {
  std::vector<ProbeState> out;
  for (const auto& p : probes_) out.push_back({p->name(), p->saved()});
  return out;
}

void ProbeSet::restore(const std::vector<ProbeState>& states, const std::string& source) {
  if (states.size() != probes_.size())
    throw CheckpointError(fmt::format("{}: checkpoint holds {} probe states, the scene enables {} probes", source,
                                      states.size(), probes_.size()));
  for (std::size_t k = 0; k < probes_.size(); ++k) {
    Probe& p = *probes_[k];
    const ProbeState& st = states[k];
    if (st.name != p.name() || st.values.size() != p.saved().size())
      throw CheckpointError(fmt::format("{}: checkpoint holds probe '{}' with {} values where the scene's probe '{}' "
                                        "keeps {}", source, st.name, st.values.size(), p.name(), p.saved().size()));
    p.restore(st.values);
  }
}

void add_probe_summaries(const std::vector<std::shared_ptr<const Probe>>& probes, const HistoryRow& last,
                         nlohmann::json& summary) {
  std::size_t at = 0;
  for (const auto& p : probes) {
    const std::size_t n = p->columns().size();
    p->summarise(summary, last, std::span<const double>(last.probe).subspan(at, n));
    at += n;
  }
}

std::vector<std::pair<std::string, double>> final_progress(const RunResult& res) {
  return progress_of(all_columns(res.probes), res.history.back().probe);
}

}  // namespace fvpm
