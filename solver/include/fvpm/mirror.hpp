#pragma once
// Symmetry line x = x0 by mirror ghost particles (scene [symmetry]). The scene models the side
// x > x0; each stage appends to the particles the mirror images of those within `band` of the
// line, and the whole FVPM system is evaluated on the extended cloud. A real particle then sees
// exactly the neighbours (positions, supports, states) it would have in the whole, mirrored scene:
// the same exact geometry, free surface and fluxes. The ghosts' own values are their sources'
// (copy_to_ghosts). A wall in place of the line is not the same:
// it clips the supports, so the thin strip that the mirrored supports cover next to the line is
// left uncovered when particles recede from it, and shows up as spurious free surface (measured:
// beneath an impacting cylinder, verification/cases/vella_impact/README.md).
// band = 2 R_max + the Verlet skin: any real particle within reach of a real one's support.
#include <vector>

#include "fvpm/geometry.hpp"
#include "fvpm/particles.hpp"
#include "fvpm/solids.hpp"

namespace fvpm {

// The symmetry line of a scene, if any.
struct SymmetryLine {
  bool enabled = false;
  double x = 0.0;  // the line x = const [m]
};

// Indices of the particles of s within band of the line x = x0 (the ghost sources), ascending.
void select_ghost_sources(const ParticleState& s, double x0, double band, std::vector<int>& src);

// ext = s (its first s.size() particles, in order) followed by the mirror images of s[src]:
// x -> 2 x0 - x, p_x -> -p_x; y, m, p_y, R and V_evolved copied; body copied.
void extend_with_ghosts(const ParticleState& s, double x0, const std::vector<int>& src, ParticleState& ext);

// Replaces every particle of s with x < x0 by its mirror image (x -> 2 x0 - x, p_x -> -p_x). In
// the whole scene a particle that crosses the line meets its mirror partner, whose supports pass
// through each other in FVPM: the partner, now on the modelled side, carries on in its place.
void fold_across_mirror(ParticleState& s, double x0);

// Per-particle values of the ghosts from their sources: v[n + k] = sign * v[src[k]] (sign -1 for
// the x component of a vector). A ghost's own geometry is incomplete at the outer edge of the
// band (no ghosts beyond it), so its volume, primitives, gradient and transport velocity are
// taken from its source, never computed: only the real particles' geometry is used as computed.
void copy_to_ghosts(std::vector<double>& v, int n, const std::vector<int>& src, double sign = 1.0);

// Exact geometry of the particles of s (one-off, outside the stage loop: the initial state). With
// a symmetry line it is computed on s plus the ghosts within 2 R_max of the line, and entries
// i < s.size() are those of the real particles. Throws std::invalid_argument naming symmetry.x if a
// particle is not on the modelled side x > x.
void compute_geometry_with_ghosts(const ParticleState& s, const Solids& solids, const SymmetryLine& line, Geometry& geo);

}  // namespace fvpm
