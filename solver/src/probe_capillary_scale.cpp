#include "fvpm/probe_capillary_scale.hpp"

#include <numbers>

namespace fvpm {

namespace {

double free_perimeter(const Scene::Drop& drop) {
  const bool on_wall = drop.on_wall >= 0;
  return drop.shape == "circle" ? std::numbers::pi * drop.L : (on_wall ? 3.0 : 4.0) * drop.L;
}

}  // namespace

double capillary_energy(const Scene& scene) {
  const bool reports_half = scene.symmetry.enabled && !scene.symmetry.horizontal;  // mirror.hpp reported_images
  return scene.fluid.sigma * free_perimeter(scene.drop) * (reports_half ? 0.5 : 1.0);
}

CapillaryScaleProbe::CapillaryScaleProbe(const Scene& scene, const PhysicsConfig& cfg)
    : E_surface_(capillary_energy(scene)), sigma_(cfg.surface_tension.sigma), mu_(cfg.viscous.mu) {}

void CapillaryScaleProbe::observe(const ProbeView&, const Diagnostics& d, std::vector<double>& values) {
  values.push_back(d.KE / E_surface_);
  values.push_back(mu_ > 0 ? d.max_speed / (sigma_ / mu_) : 0.0);
}

void CapillaryScaleProbe::summarise(nlohmann::json& summary, const HistoryRow&, std::span<const double> own) const {
  summary["final"]["KE_star"] = own[0];
  summary["final"]["u_star"] = own[1];
}

}  // namespace fvpm
