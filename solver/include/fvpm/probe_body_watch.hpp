#pragma once
// [probe.body_watch]: the float/sink classifier (body_watch.hpp) on the first disc of a dynamic
// [body] under gravity, fed every step. It ends the run once it has decided ("body floats",
// "body sinks"); at run.t_end a body still held by its menisci floats. summary.json: impact.
#include "fvpm/body_watch.hpp"
#include "fvpm/probe.hpp"

namespace fvpm {

class BodyWatchProbe : public Probe {
 public:
  BodyWatchProbe(const Scene& scene, const PhysicsConfig& cfg);
  std::string name() const override { return "body_watch"; }
  bool decided(const ProbeView& v) override { return watch_.observe(sample(v)) != Outcome::open; }
  void observe(const ProbeView&, const Diagnostics&, std::vector<double>&) override {}
  void at_end(const ProbeView& v) override { watch_.finish(sample(v)); }
  std::string decision() const override;
  void summarise(nlohmann::json& summary, const HistoryRow&, std::span<const double>) const override;
  std::vector<double> saved() const override { return {watch_.max_depth()}; }
  void restore(const std::vector<double>& state) override;
  const BodyWatch& watch() const { return watch_; }

 private:
  static BodySample sample(const ProbeView& v);
  Vec2 g_;
  double datum_, radius_, sink_depth_;
  BodyWatch watch_;
};

// The float/sink outcome of a run: "floats", "sinks", or "open" (undecided, or no body watch).
std::string body_outcome(const RunResult& r);

}  // namespace fvpm
