#include "harness/drop_data.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "fvpm/output.hpp"
#include "fvpm/probe_laplace_pressure.hpp"
#include "fvpm/setup.hpp"

namespace fvpm::verify {

Rows pressure_error_rows(const RunResult& r) {
  Rows rows;
  const double p_AN = laplace_pressure(r);
  for (int i = 0; i < r.state.size(); ++i) {
    const double rx = r.state.x[i] - r.final.centroid.x(), ry = r.state.y[i] - r.final.centroid.y();
    rows.push_back({std::hypot(rx, ry) / r.final.R_drop, (r.prim.p[i] - p_AN) / p_AN,
                    double(r.geometry.free_surface[i])});
  }
  return rows;
}

double tau_nominal(const Scene& s) {
  const double R = s.drop.L / std::sqrt(std::numbers::pi);
  return 2.0 * std::numbers::pi * std::sqrt(s.fluid.rho0 * R * R * R / (6.0 * s.fluid.sigma));
}

std::string write_two_size_cloud(const std::filesystem::path& path, const Scene& s, double R_small_dx, double R_large_dx) {
  ParticleState p = make_drop_lattice(s);
  const int n = s.drop.L_over_dx;
  const double dx = lattice_spacing(s);
  for (int i = 0; i < p.size(); ++i) p.R[i] = ((i / n + i % n) % 2 ? R_large_dx : R_small_dx) * dx;
  initialise_at_rest(p, Solids{}, s.fluid.rho0);
  CsvTable t({"x", "y", "u", "v", "m", "R"});
  t.comment(fmt::format("two-size square drop: L/dx = {}, jitter {} dx (seed {}), R/dx = {} and {} in a checkerboard", n,
                        s.drop.jitter, s.drop.seed, R_small_dx, R_large_dx));
  for (int i = 0; i < p.size(); ++i) t.row({p.x[i], p.y[i], 0.0, 0.0, p.m[i], p.R[i]});
  write_file_atomic(path, t.str());
  return path.string();
}

}  // namespace fvpm::verify
