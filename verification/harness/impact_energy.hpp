#pragma once
// Energy budget of a cylinder impact (vella_impact case) from the body's recorded trajectory,
// against the quasi-static fixed-angle model (vella_model.hpp). Units as there: lengths in l_c,
// forces per unit length in sigma, energies in sigma l_c, time in sqrt(l_c / g); the body's mass
// per unit length is W.
//
// The body's equation of motion gives 1/2 W F^2 = 1/2 W V^2 + G(Z_c), with G = int (F - W) dZ_c the
// net work the liquid has done against it: a body reaches a depth only while 1/2 W F^2 > G there.
#include <cstddef>
#include <string>
#include <vector>

#include "harness/table.hpp"

namespace fvpm::verify {

// Columns of a recorded trajectory (one row per history row of `fvpm run`): time, centre depth below
// the initial surface, velocity along g, vertical force of the liquid on the body (+ up), body contact
// points, the whole bath's liquid kinetic energy.
enum TrajectoryColumn : std::size_t { kTime = 0, kDepth, kVelocity, kForce, kContacts, kLiquidKE };
extern const std::vector<std::string> trajectory_columns;  // their names in the data files

// Centred running mean of column `col` over `window` (time in column 0), one value a row. Windows that
// reach past either end are cut there; `full`, if given, gets one flag a row: the window was whole.
std::vector<double> centred_mean(const Rows& rows, std::size_t col, double window, std::vector<bool>* full = nullptr);

// G at every row, trapezoidal in the recorded depth, 0 at the first row.
std::vector<double> net_work(const Rows& trajectory, double W);

// The budget up to the deepest point (the decision, for a sinking run).
struct ImpactEnergy {
  double impact_energy;      // 1/2 W F^2
  double depth;              // deepest centre depth Z_d
  double body_KE;            // 1/2 W V^2 there
  double gravity_work;       // W (Z_d - Z_start)
  double liquid_work;        // int F dZ_c, FVPM
  double liquid_work_model;  // int F dZ_c along the fixed-angle path from first touch to Z_d
  double residual;           // impact_energy - body_KE + gravity_work - liquid_work: ~0 if the force moved the body
  double liquid_KE_peak;     // largest liquid kinetic energy up to Z_d
  double liquid_KE;          // liquid kinetic energy at Z_d
};
// Requires a non-empty trajectory; the model's depth is capped at its menisci-meet state.
ImpactEnergy impact_energy(const Rows& trajectory, double W, double F, double R, double theta_rad);

}  // namespace fvpm::verify
