#include "fvpm/setup.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

namespace fvpm {

double lattice_spacing(const Scene& scene) { return scene.drop.L / scene.drop.L_over_dx; }

ParticleState make_drop_lattice(const Scene& scene) {
  const double dx = lattice_spacing(scene), L = scene.drop.L;
  const int n = scene.drop.L_over_dx;
  const bool circle = scene.drop.shape == "circle";
  if (!circle && scene.drop.shape != "square")
    throw std::invalid_argument("drop.shape '" + scene.drop.shape + "' is not square or circle");
  std::mt19937_64 rng(scene.drop.seed);
  // Explicit uniform in [-1, 1): std distributions are implementation-defined.
  auto uniform = [&] { return 2.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53 - 1.0; };
  ParticleState s;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      double px = (a + 0.5) * dx - 0.5 * L, py = (b + 0.5) * dx - 0.5 * L;
      if (circle && px * px + py * py > 0.25 * L * L) continue;
      if (scene.drop.jitter > 0) {
        px += scene.drop.jitter * dx * uniform();
        py += scene.drop.jitter * dx * uniform();
      }
      s.x.push_back(px + scene.drop.centre_x);
      s.y.push_back(py + scene.drop.centre_y);
    }
  const int N = static_cast<int>(s.x.size());
  s.R.assign(N, scene.kernel.R_over_dx * dx);
  s.m.assign(N, 0.0);
  s.px.assign(N, 0.0);
  s.py.assign(N, 0.0);
  s.V_evolved.assign(N, 0.0);
  return s;
}

void initialise_at_rest(ParticleState& s, const Solids& solids, double rho0) {
  NeighbourList nbr;
  Geometry geo;
  build_neighbours(s.x, s.y, s.R, nbr);
  compute_geometry(s.x, s.y, s.R, solids, nbr, geo);
  for (int i = 0; i < s.size(); ++i) {
    s.m[i] = rho0 * geo.V[i];
    s.V_evolved[i] = geo.V[i];
    s.px[i] = 0.0;
    s.py[i] = 0.0;
  }
}

}  // namespace fvpm
