#include "fvpm/probe_at_rest.hpp"

#include <cmath>

#include "fvpm/probe_capillary_scale.hpp"

namespace fvpm {

AtRestProbe::AtRestProbe(const Scene& scene, const PhysicsConfig& cfg)
    : E_surface_(capillary_energy(scene)), KE_star_(scene.probe.at_rest.KE_star), hold_(scene.probe.at_rest.hold),
      images_(reported_images(cfg.mirror).size()) {}

namespace {

// Summed in particle order, each particle once per reported image (the same energy in each):
// the same bits at any thread count.
double kinetic_energy(const ParticleState& s, std::size_t images) {
  double KE = 0.0;
  for (int i = 0; i < s.size(); ++i)
    for (std::size_t k = 0; k < images; ++k) KE += 0.5 * (s.px[i] * s.px[i] + s.py[i] * s.py[i]) / s.m[i];
  return KE;
}

}  // namespace

bool AtRestProbe::decided(const ProbeView& v) {
  if (reached()) return true;
  const double ke_star = kinetic_energy(v.s, images_) / E_surface_;
  if (!(ke_star <= KE_star_)) {
    below_since_ = nan;
    return false;
  }
  if (std::isnan(below_since_)) below_since_ = v.t;
  if (v.t - below_since_ < hold_) return false;
  t_reached_ = v.t;
  KE_star_reached_ = ke_star;
  return true;
}

void AtRestProbe::summarise(nlohmann::json& summary, const HistoryRow&, std::span<const double>) const {
  nlohmann::json j = {{"reached", reached()}, {"KE_star_threshold", KE_star_}, {"hold", hold_}};
  j["t"] = reached() ? nlohmann::json(t_reached_) : nlohmann::json(nullptr);
  j["KE_star"] = reached() ? nlohmann::json(KE_star_reached_) : nlohmann::json(nullptr);
  summary["at_rest"] = j;
}

}  // namespace fvpm
