#pragma once
// Particle shifting: a transport velocity x_dot = u + delta_u that moves particles from crowded
// toward sparse regions, so that a stretched part of the cloud is refilled (the row next to a wall
// under a spreading drop, verification/cases/contact_angle/README.md). Off unless the scene sets
// transport.shift_speed > 0; the fluxes stay conservative because the interparticle and wall terms
// are already written for x_dot != u (docs/method.md 2.3, moving-interface AUSM+-up).
//
// Law (Lind et al. 2012 in velocity form): delta_u_i = -U_s R_i sum_j V_j grad_i W(|x_i - x_j|),
// W the 2-D Wendland C2 kernel with support R_i + R_j (the neighbour-list range), so the sum is
// the gradient of the particle concentration and vanishes on a uniform lattice. Boundaries:
//   * solids: mirror images of i and of its neighbours across the solid's tangent line at their
//     foot points complete the sum, so a lattice at (k + 1/2) dx from a wall feels no push;
//   * free surface: the docs/method.md 2.3 free-surface term -rho (u - x_dot) . E_i must vanish, so a
//     free-surface particle keeps only the part of delta_u tangent to its exposed area vector E_i,
//     and a particle next to one (its band) loses the part along the sum of its free-surface
//     neighbours' E_j (otherwise the missing liquid outside would push it into the surface);
//   * within half a support radius of a solid, the part toward it is dropped as well (a contact
//     particle's tangential shift can point into the wall); walls.hpp's approach correction, with
//     its floor, then keeps every centre at least 0.25 dx from the wall.
// Not bit-identical to Lagrangian transport, and it leaves a small steady circulation (KE* ~ 1e-6
// to 1e-5 on a wall, verification/cases/contact_angle/README.md), so the paper's cases run without it.
//
// The stage's transport velocity (transport_velocity, at the end) is u plus shifting plus the
// wall-approach correction of walls.hpp; every term reads it (StageView::tx, ty).
#include <vector>

#include "fvpm/geometry.hpp"
#include "fvpm/neighbours.hpp"
#include "fvpm/solids.hpp"
#include "fvpm/stage.hpp"

namespace fvpm {

struct ShiftInputs {
  const std::vector<double>& x;
  const std::vector<double>& y;
  const std::vector<double>& R;
  const NeighbourList& nbr;
  const Geometry& geo;
  const Solids& solids;
};

// Adds delta_u (speed scale U_s [m/s]) to (ux, uy), per particle; deterministic for any thread count.
void add_shifting_velocity(const ShiftInputs& in, double U_s, std::vector<double>& ux, std::vector<double>& uy);

// d/dr of the 2-D Wendland C2 kernel with support radius `support` (W integrates to 1) [1/m^3].
double wendland_c2_dwdr(double r, double support);

// Parameters of the transport velocity (scene [transport], and the lattice spacing).
struct TransportParams {
  // Speed scale of particle shifting [m/s]; 0 = Lagrangian transport, not computed.
  double shift_speed = 0.0;
  // Wall layer of the wall-approach correction (walls.hpp wall_approach_correction) [m]
  // (setup.cpp: 0.5 dx, the initial lattice distance). 0: 0.5 R_i.
  double wall_layer = 0.0;
  // Floor of that correction (walls.hpp; setup.cpp: 0.25 dx with shifting, else 0) [m].
  double wall_floor = 0.0;
  bool shifting() const { return shift_speed > 0.0; }
};

// The stage's transport velocity into (xdot, ydot): u, plus the shifting velocity if enabled, then
// the wall-approach correction of that velocity summed over the solid faces of i. Reads neither
// v.tx nor v.ty. Called only with solids or shifting: elsewhere x_dot = u.
void transport_velocity(const StageView& v, const TransportParams& prm, std::vector<double>& xdot,
                        std::vector<double>& ydot);

}  // namespace fvpm
