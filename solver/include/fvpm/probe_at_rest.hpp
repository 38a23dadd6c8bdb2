#pragma once
// [probe.at_rest]: ends the run once the flow is at rest, KE / (sigma P) <= KE_star without a
// break for `hold` seconds (P the initial free perimeter, as capillary_scale's KE_star). A single
// instant below the threshold proves nothing: an oscillating drop passes through KE ~ 0 twice a
// period, so `hold` should exceed the slowest period the scene can ring at. Checked every step.
// KE is the diagnostics' (mirror.hpp reported_images): the whole drop's in a quarter scene.
// summary.json: at_rest; stop_reason "at rest".
#include <cmath>
#include <limits>

#include "fvpm/probe.hpp"

namespace fvpm {

class AtRestProbe : public Probe {
 public:
  AtRestProbe(const Scene& scene, const PhysicsConfig& cfg);
  std::string name() const override { return "at_rest"; }
  bool decided(const ProbeView& v) override;
  void observe(const ProbeView&, const Diagnostics&, std::vector<double>&) override {}
  std::string decision() const override { return reached() ? "at rest" : ""; }
  void summarise(nlohmann::json& summary, const HistoryRow&, std::span<const double>) const override;
  std::vector<double> saved() const override { return {below_since_}; }
  void restore(const std::vector<double>& state) override { below_since_ = state.at(0); }
  bool reached() const { return !std::isnan(t_reached_); }
  double t_reached() const { return t_reached_; }  // [s]; NaN until at rest

 private:
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double E_surface_, KE_star_, hold_;
  std::size_t images_;  // copies of each particle in the reported KE
  double below_since_ = nan;  // start of the current stretch below the threshold [s]; NaN above it
  double t_reached_ = nan;
  double KE_star_reached_ = nan;
};

}  // namespace fvpm
