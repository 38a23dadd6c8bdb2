#pragma once
// Initial particle sets from the scene: lattice drops (method.md 8.4). Masses are rho0 * V_i with
// the exact geometric volume, so every particle starts at rho0 (p = 0) whatever its exposure.
#include "fvpm/particles.hpp"
#include "fvpm/scene.hpp"

namespace fvpm {

// Centres and radii of the scene's drop: square lattice of spacing dx = L / L_over_dx,
// centres at (k + 1/2) dx, optionally jittered (fixed seed), support radius R_over_dx * dx.
ParticleState make_drop_lattice(const Scene& scene);

// Sets m = rho0 V_i and zero momentum.
void initialise_at_rest(ParticleState& s, const Solids& solids, double rho0);

// Lattice spacing of the scene's drop [m].
double lattice_spacing(const Scene& scene);

}  // namespace fvpm
