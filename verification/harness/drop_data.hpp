#pragma once
// Data rows shared by the drop cases' figures.
#include "fvpm/simulation.hpp"
#include "harness/table.hpp"

namespace fvpm::verify {

// Per particle at the end of a run: r* = |x_i - centroid| / R, eps_p_i = (p_i - p_AN) / p_AN,
// free-surface flag (paper Figs. 5 and 13).
Rows pressure_error_rows(const RunResult& r);

// Nominal Rayleigh period of a drop of area L^2 (R = L / sqrt(pi), paper eq. 18): the t* unit in
// which the drop cases state their end times [s].
double tau_nominal(const Scene& s);

}  // namespace fvpm::verify
