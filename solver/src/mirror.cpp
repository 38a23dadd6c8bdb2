#include "fvpm/mirror.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "fvpm/neighbours.hpp"

namespace fvpm {

void select_ghost_sources(const ParticleState& s, double x0, double band, std::vector<int>& src) {
  src.clear();
  for (int i = 0; i < s.size(); ++i)
    if (s.x[i] - x0 < band) src.push_back(i);
}

void extend_with_ghosts(const ParticleState& s, double x0, const std::vector<int>& src, ParticleState& ext) {
  const int n = s.size(), g = static_cast<int>(src.size());
  ext.resize(n + g);
  for (int i = 0; i < n; ++i) ext.copy_particle(i, s, i);
  for (int k = 0; k < g; ++k) {
    const int i = src[k], e = n + k;
    ext.copy_particle(e, s, i);  // then mirrored: x about x0, and the x momentum
    ext.x[e] = 2.0 * x0 - s.x[i];
    ext.px[e] = -s.px[i];
  }
  ext.body = s.body;
}

void fold_across_mirror(ParticleState& s, double x0) {
  for (int i = 0; i < s.size(); ++i)
    if (s.x[i] < x0) {
      s.x[i] = 2.0 * x0 - s.x[i];
      s.px[i] = -s.px[i];
    }
}

void copy_to_ghosts(std::vector<double>& v, int n, const std::vector<int>& src, double sign) {
  for (std::size_t k = 0; k < src.size(); ++k) v[n + k] = sign * v[src[k]];
}

void compute_geometry_with_ghosts(const ParticleState& s, const Solids& solids, const SymmetryLine& line, Geometry& geo) {
  NeighbourList nbr;
  if (!line.enabled) {
    build_neighbours(s.x, s.y, s.R, nbr);
    compute_geometry(s.x, s.y, s.R, solids, nbr, geo);
    return;
  }
  for (int i = 0; i < s.size(); ++i)
    if (!(s.x[i] > line.x))
      throw GeometryError(fmt::format("key 'symmetry.x' = {}: particle {} at ({}, {}) is not on the modelled side x > {}",
                                              line.x, i, s.x[i], s.y[i], line.x));
  const double rmax = s.R.empty() ? 0.0 : *std::max_element(s.R.begin(), s.R.end());
  std::vector<int> src;
  ParticleState ext;
  select_ghost_sources(s, line.x, 2.0 * rmax, src);
  extend_with_ghosts(s, line.x, src, ext);
  build_neighbours(ext.x, ext.y, ext.R, nbr);
  compute_geometry(ext.x, ext.y, ext.R, solids, nbr, geo);
}

}  // namespace fvpm
