#include "harness/impact_energy.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>

#include "harness/vella_model.hpp"

namespace fvpm::verify {

const std::vector<std::string> trajectory_columns{"t", "depth", "velocity", "force_y", "contacts", "liquid_KE"};

std::vector<double> centred_mean(const Rows& rows, std::size_t col, double window, std::vector<bool>* full) {
  std::vector<double> out;
  std::size_t a = 0, b = 0;
  double sum = 0;
  for (const auto& row : rows) {
    const double t = row[kTime];
    while (b < rows.size() && rows[b][kTime] <= t + 0.5 * window) sum += rows[b++][col];
    while (rows[a][kTime] < t - 0.5 * window) sum -= rows[a++][col];
    out.push_back(sum / double(b - a));
    if (full) full->push_back(t - 0.5 * window >= rows.front()[kTime] && t + 0.5 * window <= rows.back()[kTime]);
  }
  return out;
}

std::vector<double> net_work(const Rows& tr, double W) {
  std::vector<double> G;
  for (std::size_t k = 0; k < tr.size(); ++k)
    G.push_back(k == 0 ? 0.0
                       : G.back() + (0.5 * (tr[k][kForce] + tr[k - 1][kForce]) - W) * (tr[k][kDepth] - tr[k - 1][kDepth]));
  return G;
}

ImpactEnergy impact_energy(const Rows& tr, double W, double F, double R, double theta_rad) {
  if (tr.empty()) throw std::invalid_argument("impact_energy: empty trajectory");
  std::size_t deep = 0;
  for (std::size_t k = 0; k < tr.size(); ++k)
    if (tr[k][kDepth] > tr[deep][kDepth]) deep = k;
  ImpactEnergy e{};
  e.impact_energy = 0.5 * W * F * F;
  e.depth = tr[deep][kDepth];
  e.body_KE = 0.5 * W * tr[deep][kVelocity] * tr[deep][kVelocity];
  e.gravity_work = W * (e.depth - tr[0][kDepth]);
  e.liquid_work = net_work(tr, W)[deep] + e.gravity_work;
  const double meet = fixed_angle_centre_depth(std::numbers::pi, R, theta_rad);
  e.liquid_work_model = fixed_angle_work(std::min(e.depth, meet), R, theta_rad);
  e.residual = e.impact_energy - e.body_KE + e.gravity_work - e.liquid_work;
  for (std::size_t k = 0; k <= deep; ++k) e.liquid_KE_peak = std::max(e.liquid_KE_peak, tr[k][kLiquidKE]);
  e.liquid_KE = tr[deep][kLiquidKE];
  return e;
}

}  // namespace fvpm::verify
