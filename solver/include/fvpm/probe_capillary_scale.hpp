#pragma once
// [probe.capillary_scale]: the flow in capillary units, as history columns:
//   KE_star = KE / (sigma P), P the initial free perimeter (Moghimi & Quinlan 2018, Fig. 15): 4 L
//             for the square (3 L resting on a wall), pi L for the circle; a rectangle takes the
//             square's. With a vertical mirror line alone the KE reported is the modelled half's
//             (mirror.hpp reported_images) and P is halved with it (the line is no free surface),
//             so KE_star is the whole drop's in every scene;
//   u_star  = max speed / (sigma / mu), 0 without viscosity.
#include "fvpm/probe.hpp"

namespace fvpm {

// sigma P of the part of the drop the diagnostics report, the energy scale of KE_star [J/m].
double capillary_energy(const Scene& scene);

class CapillaryScaleProbe : public Probe {
 public:
  CapillaryScaleProbe(const Scene& scene, const PhysicsConfig& cfg);
  std::string name() const override { return "capillary_scale"; }
  std::vector<ProbeColumn> columns() const override {
    return {{"KE_star", "KE", "KE*"}, {"u_star", "Mach_max"}};
  }
  void observe(const ProbeView&, const Diagnostics& d, std::vector<double>& values) override;
  void summarise(nlohmann::json& summary, const HistoryRow&, std::span<const double> own) const override;
  double surface_energy() const { return E_surface_; }  // sigma P [J/m]

 private:
  double E_surface_, sigma_, mu_;
};

}  // namespace fvpm
