#pragma once
// Mechanical energy of a free drop per unit depth at one captured time (simulation.hpp Capture):
//   kinetic  sum_i m_i |u_i|^2 / 2
//   surface  sigma * sum over free-surface vertices (i, j) of |x_i - x_j|
//   elastic  sum_i m_i e(rho_i), e the Tait internal energy per unit mass (de/drho = p / rho^2)
// The surface term is the potential of the cohesion model for equal radii: each vertex pulls i
// and j together with force sigma along the centre line (surface_tension.hpp), which is minus the
// gradient of sigma |x_i - x_j|. With unequal radii the force follows the common tangent instead,
// so the sum is then only an approximation of the surface energy.
#include <vector>

#include "fvpm/eos.hpp"
#include "fvpm/simulation.hpp"

namespace fvpm::verify {

struct DropEnergy {
  double kinetic = 0, surface = 0, elastic = 0;
  double total() const { return kinetic + surface + elastic; }
};

// Tait internal energy per unit mass, zero (and minimal) at rho0 [J/kg].
double tait_internal_energy(const TaitEOS& eos, double rho);

// sigma * length of the polygon through the free-surface vertices' particle pairs, from a fresh
// geometry sweep of the centres (no solids) [J/m].
double cohesion_energy(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& R,
                       double sigma);

// R: the support radii (constant in time, RunResult::state.R).
DropEnergy drop_energy(const Capture& c, const std::vector<double>& R, double sigma, const TaitEOS& eos);

}  // namespace fvpm::verify
