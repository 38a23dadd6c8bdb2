#pragma once
// Initial particle sets from the scene: lattice drops (docs/method.md 8.4). Masses are rho0 * V_i with
// the exact geometric volume, so every particle starts at rho0 (p = 0) whatever its exposure.
#include <string>

#include "fvpm/hydrostatic.hpp"
#include "fvpm/mirror.hpp"
#include "fvpm/particles.hpp"
#include "fvpm/physics.hpp"
#include "fvpm/scene.hpp"

namespace fvpm {

// Memory a particle needs in a run, an upper bound [bytes]: the peak resident size grows by
// 3.1 KB per particle (square drop, 1e4 to 9e4 particles, one thread).
inline constexpr double bytes_per_particle = 4096;

// The most particles this machine's memory holds at bytes_per_particle.
long max_particles();

// Refuses a start of `particles` particles that would not fit in memory: SceneError naming the
// scene, `key_value` ("key 'drop.height' = 1e7") and the estimate.
void check_fits_in_memory(const Scene& scene, double particles, const std::string& key_value);

// Centres and radii of the scene's drop: square lattice of spacing dx = L / L_over_dx,
// centres at (k + 1/2) dx, optionally jittered (fixed seed), support radius R_over_dx * dx.
// With drop.on_wall = b >= 0 the lattice sits on wall b: centres at (k + 1/2) dx from the wall,
// the base centred on the foot point of (centre_x, centre_y) (scene.hpp). A rectangle (a bath) has
// lattice_rows() rows. Points within dx/2 of the [body] disc are left out. With symmetry lines a
// free drop is laid whole and only its points on the modelled side are kept (each with the jitter
// it has in the whole lattice): the modelled part of the whole scene, exactly. A point on a line
// (within dx/4) is refused, since its particle would coincide with its own ghost.
ParticleState make_drop_lattice(const Scene& scene);

// Sets m = rho0 V_i and zero momentum (V with the mirror ghosts of the symmetry lines, mirror.hpp).
void initialise_at_rest(ParticleState& s, const Solids& solids, double rho0, const SymmetryLines& lines = {});

// The scene's initial state: the drop lattice at rest, or an earlier run's final.csv
// ([initial] from), with the optional deformation map applied about the mass centroid (of the
// whole drop in a quarter scene: mirror.hpp reported_images).
ParticleState make_initial_state(const Scene& scene, const Solids& solids);

// The scene's [symmetry] lines (mirror.hpp).
SymmetryLines symmetry_lines(const Scene& scene);

// The scene's walls and body as the solver's solids (a body on a symmetry line is its half).
Solids scene_solids(const Scene& scene);

// Physics settings of a scene.
PhysicsConfig physics_config(const Scene& scene);

// Paper eq. (21): x' = sqrt(2/sin phi) sin(phi/2) x, y' = sqrt(2/sin phi) cos(phi/2) y, phi = e pi,
// about (cx, cy). Area preserving (Jacobian 1); aspect ratio tan(phi/2).
void apply_ellipse_map(ParticleState& s, double e, double cx, double cy);

// Lattice spacing of the scene's drop [m], and its number of rows (L_over_dx but for a rectangle).
double lattice_spacing(const Scene& scene);
int lattice_rows(const Scene& scene);

// Sets m = rho_h(x_i) V_i (the hydrostatic density, hydrostatic.hpp) and zero momentum: a bath
// that starts in the discrete equilibrium of the well-balanced gravity terms.
void apply_hydrostatic_density(ParticleState& s, const Geometry& geo, const Hydrostatic& h);

}  // namespace fvpm
