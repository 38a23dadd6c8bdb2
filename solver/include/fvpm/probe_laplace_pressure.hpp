#pragma once
// [probe.laplace_pressure]: the pressure of a drop against the Laplace pressure of its radius,
// p_AN = sigma / R (Moghimi & Quinlan 2018, eq. 19; R = sqrt(sum V_i / pi), eq. 20), as history
// columns: eps_p = (p_mean - p_AN) / p_AN and p_spread = max |p_i - p_mean| / p_AN (0 when
// sigma = 0).
#include "fvpm/probe.hpp"

namespace fvpm {

class LaplacePressureProbe : public Probe {
 public:
  explicit LaplacePressureProbe(const PhysicsConfig& cfg) : sigma_(cfg.surface_tension.sigma) {}
  std::string name() const override { return "laplace_pressure"; }
  std::vector<ProbeColumn> columns() const override { return {{"eps_p", "R", "eps_p"}, {"p_spread", "eps_p"}}; }
  void observe(const ProbeView& v, const Diagnostics& d, std::vector<double>& values) override;
  void summarise(nlohmann::json& summary, const HistoryRow& last, std::span<const double> own) const override;
  double p_AN(double R) const { return sigma_ / R; }  // [Pa]

 private:
  double sigma_;
};

// p_AN of the final state of a run with [probe.laplace_pressure] [Pa].
double laplace_pressure(const RunResult& r);

}  // namespace fvpm
