#pragma once
// [probe.rayleigh]: the history column t_star = t / tau, the drop cases' time unit, with
// tau = 2 pi sqrt(rho0 R^3 / (6 sigma)) the period of the n = 2 Rayleigh mode of a free drop
// (Moghimi & Quinlan 2018, eq. 18), R = sqrt(sum V_i / pi) measured at step 0.
#include "fvpm/probe.hpp"

namespace fvpm {

class RayleighProbe : public Probe {
 public:
  explicit RayleighProbe(const PhysicsConfig& cfg) : rho0_(cfg.eos.rho0), sigma_(cfg.surface_tension.sigma) {}
  std::string name() const override { return "rayleigh"; }
  std::vector<ProbeColumn> columns() const override { return {{"t_star", "t"}}; }
  void start(const ProbeView&, const Diagnostics& d) override;
  void observe(const ProbeView& v, const Diagnostics&, std::vector<double>& values) override;
  void summarise(nlohmann::json& summary, const HistoryRow& last, std::span<const double>) const override;
  std::vector<double> saved() const override { return {tau_}; }
  void restore(const std::vector<double>& state) override { tau_ = state.at(0); }
  // [s]: 0 before step 0, infinite without surface tension.
  double tau() const { return tau_; }

 private:
  double rho0_, sigma_, tau_ = 0;
};

// The Rayleigh period of a run with [probe.rayleigh] [s].
double rayleigh_period(const RunResult& r);

}  // namespace fvpm
