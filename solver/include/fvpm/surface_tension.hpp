#pragma once
// Cohesion (paper eqs. 13, 15; method.md 9.1): at each free-surface vertex, where the exposed
// arcs of particles i and j meet, an equal and opposite force sigma along the common tangent of
// the two support circles. No curvature estimate.
#include <vector>

#include "fvpm/geometry.hpp"

namespace fvpm {

// Unit direction of the cohesive force on i from the vertex P shared with j: the external common
// tangent of the circles (x_i, R_i), (x_j, R_j) on P's side; the centre line for equal radii.
Vec2 cohesion_direction(const Vec2& x_i, double R_i, const Vec2& x_j, double R_j, const Vec2& P);

// Adds sigma * direction to fx, fy for every vertex. Each vertex is seen from both of its
// particles' arcs; each sighting applies half the pair force to both, so momentum is conserved
// exactly even when round-off lets only one side see a sliver arc.
void add_cohesion(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& R,
                  const Geometry& g, double sigma, std::vector<double>& fx, std::vector<double>& fy);

}  // namespace fvpm
