#include "harness/drop_energy.hpp"

#include <cmath>
#include <set>
#include <tuple>

#include "fvpm/geometry.hpp"
#include "fvpm/neighbours.hpp"

namespace fvpm::verify {

double tait_internal_energy(const TaitEOS& eos, double rho) {
  // e = B/rho0 [ (r^(gamma-1) - 1) / (gamma-1) + 1/r - 1 ], r = rho / rho0: integral of p / rho^2.
  const double r = rho / eos.rho0, g = eos.gamma;
  return eos.stiffness() / eos.rho0 * ((std::pow(r, g - 1.0) - 1.0) / (g - 1.0) + 1.0 / r - 1.0);
}

double cohesion_energy(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& R,
                       double sigma) {
  NeighbourList nbr;
  Geometry g;
  build_neighbours(x, y, R, nbr);
  compute_geometry(x, y, R, Solids{}, nbr, g);
  // A vertex is seen from the arcs of both its particles (or, for round-off slivers, of one):
  // count each (pair, side of the centre line) once, as the cohesion model applies one force.
  std::set<std::tuple<int, int, int>> vertices;
  double length = 0;
  auto add = [&](int i, const ArcEnd& e, const Vec2& P) {
    if (!e.is_particle()) return;
    const int lo = std::min(i, e.who), hi = std::max(i, e.who);
    const Vec2 a(x[lo], y[lo]), b(x[hi], y[hi]);
    const Vec2 d = b - a, q = P - a;
    const int side = d.x() * q.y() - d.y() * q.x() > 0 ? 1 : -1;
    if (vertices.insert({lo, hi, side}).second) length += d.norm();
  };
  for (const ExposedArc& arc : g.arcs) {
    add(arc.i, arc.start, arc.point_a);
    add(arc.i, arc.end, arc.point_b);
  }
  return sigma * length;
}

DropEnergy drop_energy(const Capture& c, const std::vector<double>& R, double sigma, const TaitEOS& eos) {
  DropEnergy e;
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    e.kinetic += 0.5 * c.m[i] * (c.u[i] * c.u[i] + c.v[i] * c.v[i]);
    e.elastic += c.m[i] * tait_internal_energy(eos, c.rho[i]);
  }
  e.surface = cohesion_energy(c.x, c.y, R, sigma);
  return e;
}

}  // namespace fvpm::verify
