#include "fvpm/probe_laplace_pressure.hpp"

#include <algorithm>
#include <cmath>

namespace fvpm {

void LaplacePressureProbe::observe(const ProbeView& v, const Diagnostics& d, std::vector<double>& values) {
  const double p_AN = this->p_AN(d.R_drop);
  double spread = 0;
  if (p_AN > 0)
    for (int i = 0; i < v.s.size(); ++i) spread = std::max(spread, std::abs(v.w.prim.p[i] - d.p_mean) / p_AN);
  values.push_back(p_AN > 0 ? (d.p_mean - p_AN) / p_AN : 0.0);
  values.push_back(spread);
}

void LaplacePressureProbe::summarise(nlohmann::json& summary, const HistoryRow& last,
                                     std::span<const double> own) const {
  summary["final"]["eps_p"] = own[0];
  summary["final"]["p_spread"] = own[1];
  summary["final"]["p_AN"] = p_AN(last.d.R_drop);
}

double laplace_pressure(const RunResult& r) {
  return require_probe<LaplacePressureProbe>(r, "[probe.laplace_pressure]").p_AN(r.final.R_drop);
}

}  // namespace fvpm
