#include "fvpm/mirror.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "fvpm/neighbours.hpp"

namespace fvpm {

std::vector<Reflection> SymmetryLines::images() const {
  if (!enabled) return {};
  if (!horizontal) return {across_x};
  return {across_x, across_y, across_x | across_y};
}

Reflection SymmetryLines::crossed(double px, double py) const {
  if (!enabled) return 0;
  return (px < x ? across_x : 0) | (horizontal && py < y ? across_y : 0);
}

std::vector<Reflection> reported_images(const SymmetryLines& lines) {
  std::vector<Reflection> out{0};
  if (lines.horizontal)
    for (Reflection r : lines.images()) out.push_back(r);
  return out;
}

namespace {

// skin - min_i (c_i - c0 - R_i): how far from the line a support may start and still meet a real
// one (c the coordinate across the line, c0 the line's).
double ghost_reach(const std::vector<double>& c, double c0, const std::vector<double>& R, double skin) {
  double gap_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < c.size(); ++i) gap_min = std::min(gap_min, c[i] - c0 - R[i]);
  return skin - gap_min;
}

}  // namespace

void select_ghost_sources(const ParticleState& s, const SymmetryLines& lines, double skin, MirrorGhosts& ghosts) {
  ghosts.src.clear();
  ghosts.across.clear();
  const double reach_x = ghost_reach(s.x, lines.x, s.R, skin);
  const double reach_y = lines.horizontal ? ghost_reach(s.y, lines.y, s.R, skin) : 0.0;
  for (Reflection r : lines.images())
    for (int i = 0; i < s.size(); ++i) {
      const bool near_x = s.x[i] - lines.x - s.R[i] < reach_x, near_y = s.y[i] - lines.y - s.R[i] < reach_y;
      if ((r & across_x) && !near_x) continue;
      if ((r & across_y) && !near_y) continue;
      ghosts.src.push_back(i);
      ghosts.across.push_back(r);
    }
}

namespace {

// Particle i of s becomes its image across r: the position and the momentum across each line.
void reflect_particle(ParticleState& s, int i, const SymmetryLines& lines, Reflection r) {
  if (r & across_x) {
    s.x[i] = lines.reflect_x(r, s.x[i]);
    s.px[i] = -s.px[i];
  }
  if (r & across_y) {
    s.y[i] = lines.reflect_y(r, s.y[i]);
    s.py[i] = -s.py[i];
  }
}

}  // namespace

void extend_with_ghosts(const ParticleState& s, const SymmetryLines& lines, const MirrorGhosts& ghosts,
                        ParticleState& ext) {
  const int n = s.size(), g = static_cast<int>(ghosts.size());
  ext.resize(n + g);
  for (int i = 0; i < n; ++i) ext.copy_particle(i, s, i);
  for (int k = 0; k < g; ++k) {
    ext.copy_particle(n + k, s, ghosts.src[k]);
    reflect_particle(ext, n + k, lines, ghosts.across[k]);
  }
  ext.body = s.body;
}

void fold_across_mirror(ParticleState& s, const SymmetryLines& lines) {
  for (int i = 0; i < s.size(); ++i) reflect_particle(s, i, lines, lines.crossed(s.x[i], s.y[i]));
}

void copy_to_ghosts(std::vector<double>& v, int n, const MirrorGhosts& ghosts, MirrorComponent c) {
  const Reflection flips = c == MirrorComponent::x ? across_x : c == MirrorComponent::y ? across_y : 0;
  for (std::size_t k = 0; k < ghosts.size(); ++k) {
    const double value = v[ghosts.src[k]];
    v[n + k] = (ghosts.across[k] & flips) ? -value : value;
  }
}

namespace {

// Every particle on the modelled side, else the key of the line it is not beyond.
void check_modelled_side(const ParticleState& s, const SymmetryLines& lines) {
  for (int i = 0; i < s.size(); ++i) {
    if (!(s.x[i] > lines.x))
      throw GeometryError(fmt::format("key 'symmetry.x' = {}: particle {} at ({}, {}) is not on the modelled side x > {}",
                                      lines.x, i, s.x[i], s.y[i], lines.x));
    if (lines.horizontal && !(s.y[i] > lines.y))
      throw GeometryError(fmt::format("key 'symmetry.y' = {}: particle {} at ({}, {}) is not on the modelled side y > {}",
                                      lines.y, i, s.x[i], s.y[i], lines.y));
  }
}

// A one-off geometry moves nothing, but a lattice has pairs exactly tangent to the line's images,
// so the sources take a margin of a fifth of the smallest radius (a step's Verlet skin) lest
// round-off decide them.
double one_off_ghost_margin(const ParticleState& s) {
  return s.R.empty() ? 0.0 : 0.2 * *std::min_element(s.R.begin(), s.R.end());
}

}  // namespace

void compute_geometry_with_ghosts(const ParticleState& s, const Solids& solids, const SymmetryLines& lines,
                                  Geometry& geo) {
  NeighbourList nbr;
  if (!lines.enabled) {
    build_neighbours(s.x, s.y, s.R, nbr);
    compute_geometry(s.x, s.y, s.R, solids, nbr, geo);
    return;
  }
  check_modelled_side(s, lines);
  MirrorGhosts ghosts;
  ParticleState ext;
  select_ghost_sources(s, lines, one_off_ghost_margin(s), ghosts);
  extend_with_ghosts(s, lines, ghosts, ext);
  build_neighbours(ext.x, ext.y, ext.R, nbr);
  compute_geometry(ext.x, ext.y, ext.R, solids, nbr, geo);
}

}  // namespace fvpm
