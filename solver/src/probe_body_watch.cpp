#include "fvpm/probe_body_watch.hpp"

namespace fvpm {

BodyWatchProbe::BodyWatchProbe(const Scene& scene, const PhysicsConfig& cfg)
    : g_(cfg.gravity.g), datum_(cfg.gravity.hydro.datum()), radius_(scene.body.radius),
      sink_depth_(scene.probe.body_watch.sink_depth), watch_(g_, datum_, radius_, sink_depth_) {}

// At a checkpoint the watch is still open (a decision ends the run): its deepest centre depth so
// far is all it carries.
void BodyWatchProbe::restore(const std::vector<double>& state) {
  watch_ = BodyWatch(g_, datum_, radius_, sink_depth_, state.at(0));
}

std::string BodyWatchProbe::decision() const {
  return watch_.outcome() == Outcome::open ? "" : std::string("body ") + to_string(watch_.outcome());
}

BodySample BodyWatchProbe::sample(const ProbeView& v) {
  const ParticleState& s = v.s;
  return BodySample{v.t, Vec2(s.body[0], s.body[1]), Vec2(s.body[2], s.body[3]),
                    solid_contacts(v.w.geo, v.w.solids.disc_solid(0), s.size())};
}

void BodyWatchProbe::summarise(nlohmann::json& summary, const HistoryRow&, std::span<const double>) const {
  summary["impact"] = {{"outcome", to_string(watch_.outcome())}, {"t_decided", watch_.t_decided()},
                       {"max_depth", watch_.max_depth()}, {"evidence", watch_.evidence()}};
}

std::string body_outcome(const RunResult& r) {
  const auto* p = find_probe<BodyWatchProbe>(r);
  return p ? to_string(p->watch().outcome()) : "open";
}

}  // namespace fvpm
