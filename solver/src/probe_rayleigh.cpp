#include "fvpm/probe_rayleigh.hpp"

#include <cmath>
#include <numbers>

namespace fvpm {

void RayleighProbe::start(const ProbeView&, const Diagnostics& d) {
  tau_ = 2.0 * std::numbers::pi * std::sqrt(rho0_ * std::pow(d.R_drop, 3) / (6.0 * sigma_));
}

void RayleighProbe::observe(const ProbeView& v, const Diagnostics&, std::vector<double>& values) {
  values.push_back(tau_ > 0 ? v.t / tau_ : 0.0);
}

void RayleighProbe::summarise(nlohmann::json& summary, const HistoryRow& last, std::span<const double>) const {
  summary["final"]["t_star"] = last.t / tau_;
}

double rayleigh_period(const RunResult& r) { return require_probe<RayleighProbe>(r, "[probe.rayleigh]").tau(); }

}  // namespace fvpm
