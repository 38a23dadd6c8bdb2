#pragma once
// Symmetry lines by mirror ghost particles (scene [symmetry]): the vertical line x = x0 and, for
// a doubly symmetric scene, also the horizontal line y = y0. The scene models the side x > x0
// (the quarter x > x0, y > y0 with both lines); each stage appends to the particles the mirror
// images of the particles whose images can reach a real support (across x, across y, and across
// both, the corner images), and the whole FVPM system is evaluated on the extended
// cloud. A real particle then sees exactly the neighbours (positions, supports, states) it would
// have in the whole, mirrored scene: the same exact geometry, free surface and fluxes. The
// ghosts' own values are their sources' (copy_to_ghosts). A wall in place of the line is not the
// same: it clips the supports, so the thin strip that the mirrored supports cover next to the line
// is left uncovered when particles recede from it, and shows up as spurious free surface
// (measured: beneath an impacting cylinder, verification/cases/vella_impact/README.md).
// Only the images that can reach a real support are made (select_ghost_sources): on a graded
// lattice a band of 2 R_max would ghost every fine particle within 32 spacings of the line.
#include <vector>

#include "fvpm/geometry.hpp"
#include "fvpm/particles.hpp"
#include "fvpm/solids.hpp"

namespace fvpm {

// The lines an image is reflected across, as bits: a corner image has both.
using Reflection = int;
constexpr Reflection across_x = 1;  // x -> 2 x0 - x, p_x -> -p_x
constexpr Reflection across_y = 2;  // y -> 2 y0 - y, p_y -> -p_y

// The symmetry lines of a scene, if any.
struct SymmetryLines {
  bool enabled = false;     // the vertical line x = x; every mirror needs it
  double x = 0.0;           // [m]
  bool horizontal = false;  // also the horizontal line y = y (a quarter scene)
  double y = 0.0;           // [m]
  // The images that make up the whole scene with the modelled part: across x; with the
  // horizontal line also across y and across both. None without a line.
  std::vector<Reflection> images() const;
  // The lines the point (px, py) is on the wrong side of (px <= x, py <= y): 0 on the modelled side.
  Reflection crossed(double px, double py) const;
  double reflect_x(Reflection r, double px) const { return (r & across_x) ? 2.0 * x - px : px; }
  double reflect_y(Reflection r, double py) const { return (r & across_y) ? 2.0 * y - py : py; }
};

// A vector (a velocity, a momentum) under reflection r: its x (y) component flips across x (y).
inline Vec2 reflect_vector(Reflection r, double vx, double vy) {
  return Vec2((r & across_x) ? -vx : vx, (r & across_y) ? -vy : vy);
}

// The reflections the diagnostics and probes sum over, the identity (0) first. With the
// horizontal line they report the whole scene, the modelled quarter and its three images, so a
// quarter run's history and summary read as the whole run's. A vertical line alone reports the
// modelled half, as it always has: the impact case scales what it reads (impact_run.cpp).
std::vector<Reflection> reported_images(const SymmetryLines& lines);

// The mirror ghosts of a stage: ghost k is the image of real particle src[k] across across[k].
struct MirrorGhosts {
  std::vector<int> src;
  std::vector<Reflection> across;
  std::size_t size() const { return src.size(); }
  bool operator==(const MirrorGhosts&) const = default;
};

// The ghosts of the particles of s whose images can overlap a real support while no particle
// moves more than skin / 2: the images across x (ascending), then across y, then across both,
// each in ascending order. With gap_i = x_i - x0 - R_i the distance of support i from the line,
// an image across x lies at least (x_i - x0) + (x_j - x0) from any real j, so it can meet j only
// if gap_i + gap_j < skin: i is a source if gap_i < skin - min_j gap_j (per line; a corner image
// needs both). That set is closed for every value a real particle reads: a ghost k covering a
// point of another ghost's circle inside a real support meets that support too, so k is in it.
void select_ghost_sources(const ParticleState& s, const SymmetryLines& lines, double skin, MirrorGhosts& ghosts);

// ext = s (its first s.size() particles, in order) followed by the ghosts: each its source
// reflected (position and momentum; m, R and V_evolved copied); body copied.
void extend_with_ghosts(const ParticleState& s, const SymmetryLines& lines, const MirrorGhosts& ghosts,
                        ParticleState& ext);

// Replaces every particle of s on the wrong side of a line by its image across that line (both,
// if it crossed both). In the whole scene a particle that crosses a line meets its mirror partner,
// whose supports pass through each other in FVPM: the partner, now on the modelled side, carries
// on in its place.
void fold_across_mirror(ParticleState& s, const SymmetryLines& lines);

// What a per-particle value does under a reflection: a scalar stays, a vector's x (y) component
// flips across x (y).
enum class MirrorComponent { scalar, x, y };

// Per-particle values of the ghosts from their sources: v[n + k] = v[src[k]], negated for the
// component that the ghost's reflection flips. A ghost's own geometry is incomplete at the outer
// edge of the band (no ghosts beyond it), so its volume, primitives, gradient and transport
// velocity are taken from its source, never computed: only the real particles' geometry is used
// as computed.
void copy_to_ghosts(std::vector<double>& v, int n, const MirrorGhosts& ghosts,
                    MirrorComponent c = MirrorComponent::scalar);

// Exact geometry of the particles of s (one-off, outside the stage loop: the initial state). With
// symmetry lines it is computed on s plus the ghosts of select_ghost_sources, and entries
// i < s.size() are those of the real particles. Throws GeometryError naming symmetry.x (symmetry.y)
// if a particle is not on the modelled side x > x (y > y).
void compute_geometry_with_ghosts(const ParticleState& s, const Solids& solids, const SymmetryLines& lines,
                                  Geometry& geo);

}  // namespace fvpm
