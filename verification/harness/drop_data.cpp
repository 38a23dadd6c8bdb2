#include "harness/drop_data.hpp"

#include <cmath>
#include <numbers>

namespace fvpm::verify {

Rows pressure_error_rows(const RunResult& r) {
  Rows rows;
  for (int i = 0; i < r.state.size(); ++i) {
    const double rx = r.state.x[i] - r.final.centroid.x(), ry = r.state.y[i] - r.final.centroid.y();
    rows.push_back({std::hypot(rx, ry) / r.final.R_drop, (r.prim.p[i] - r.final.p_AN) / r.final.p_AN,
                    double(r.geometry.free_surface[i])});
  }
  return rows;
}

double tau_nominal(const Scene& s) {
  const double R = s.drop.L / std::sqrt(std::numbers::pi);
  return 2.0 * std::numbers::pi * std::sqrt(s.fluid.rho0 * R * R * R / (6.0 * s.fluid.sigma));
}

}  // namespace fvpm::verify
