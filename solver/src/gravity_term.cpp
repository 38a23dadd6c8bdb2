// The gravity term of a stage, about the hydrostatic state of hydrostatic.cpp, and its time-step
// limit.
#include <cmath>
#include <limits>

#include "fvpm/hydrostatic.hpp"
#include "fvpm/parallel.hpp"

namespace fvpm {

// The exposed arcs carry the part of the free-surface term -p_ambient E_i (p_ambient = 0) that
// the split about p_h leaves.
void add_gravity(const StageView& v, const GravityParams& prm, const TaitEOS& eos, std::vector<double>& p_flux,
                 Rates& r) {
  const Hydrostatic& h = prm.hydro;
  const Vec2 g = prm.g;
  const ParticleState& s = v.s;
  const int n = v.size();
  p_flux.resize(n);
  parallel_for(n, [&](int i) {
    const Vec2 xi(s.x[i], s.y[i]);
    const double ph = h.pressure(xi);
    p_flux[i] = v.prim.p[i] - ph;
    const double excess = s.m[i] - eos.density(ph) * v.geo.V[i];
    r.px[i] += excess * g.x();
    r.py[i] += excess * g.y();
  });
  for (const ExposedArc& a : v.geo.arcs) {
    const Vec2 f = h.arc_force(Vec2(s.x[a.i], s.y[a.i]), s.R[a.i], a.theta_a, a.theta_b);
    r.px[a.i] += f.x();
    r.py[a.i] += f.y();
  }
}

double dt_gravity(double dx, double g) {
  const double ga = std::abs(g);
  if (ga == 0.0) return std::numeric_limits<double>::infinity();
  return 0.25 * std::sqrt(dx / ga);
}

}  // namespace fvpm
