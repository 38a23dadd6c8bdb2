#include "fvpm/particles.hpp"
#include "fvpm/parallel.hpp"

namespace fvpm {

void Primitives::compute(const ParticleState& s, const Geometry& g, const TaitEOS& eos) {
  const int n = s.size();
  rho.resize(n); u.resize(n); v.resize(n); p.resize(n); c.resize(n);
  parallel_for(n, [&](int i) {
    rho[i] = s.m[i] / g.V[i];
    u[i] = s.px[i] / s.m[i];
    v[i] = s.py[i] / s.m[i];
    p[i] = eos.pressure(rho[i]);
    c[i] = eos.sound_speed(rho[i]);
  });
}

}  // namespace fvpm
