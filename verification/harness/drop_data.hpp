#pragma once
// Data rows shared by the drop cases' figures.
#include <filesystem>
#include <string>

#include "fvpm/simulation.hpp"
#include "harness/table.hpp"

namespace fvpm::verify {

// Per particle at the end of a run: r* = |x_i - centroid| / R, eps_p_i = (p_i - p_AN) / p_AN,
// free-surface flag (paper Figs. 5 and 13).
Rows pressure_error_rows(const RunResult& r);

// Nominal Rayleigh period of a drop of area L^2 (R = L / sqrt(pi), paper eq. 18): the t* unit in
// which the drop cases state their end times [s].
double tau_nominal(const Scene& s);

// The scene's drop lattice (jittered if the scene says so) with support radii alternating
// R_small, R_large (in lattice spacings) in a checkerboard (the lattice is laid column by column,
// index = a n + b), at rest at rho0 (m = rho0 V_i of the exact geometry), written to `path` as an
// [initial] cloud file (x, y, u, v, m, R). Returns the path.
std::string write_two_size_cloud(const std::filesystem::path& path, const Scene& s, double R_small_dx, double R_large_dx);

}  // namespace fvpm::verify
