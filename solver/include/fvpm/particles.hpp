#pragma once
// Particle state, structure of arrays. The conserved variables are integrated; primitives are
// derived from them and the stage geometry (V from the exact geometry every stage, docs/method.md 8.2 (B)).
#include <vector>

#include "fvpm/eos.hpp"
#include "fvpm/geometry.hpp"

namespace fvpm {

struct ParticleState {
  std::vector<double> x, y;    // centres [m]
  std::vector<double> m;       // mass per unit depth [kg/m]
  std::vector<double> px, py;  // momentum per unit depth [kg/s]
  std::vector<double> R;       // support radius [m] (constant in time)
  // Volume integrated with the corrected eq. (11) of docs/method.md 2.4. A diagnostic only: the fluxes
  // use the exact geometric volume; the gap between the two measures time-integration error.
  std::vector<double> V_evolved;
  // Rigid discs, 4 numbers each: centre x, y [m], velocity u, v [m/s] (Solids::discs order). A
  // disc with mass moves by its equation of motion; the others keep their prescribed velocity.
  std::vector<double> body;
  int size() const { return static_cast<int>(x.size()); }
  void resize(int n) {
    x.resize(n); y.resize(n); m.resize(n); px.resize(n); py.resize(n); R.resize(n); V_evolved.resize(n);
  }
  // Particle `to` becomes a copy of particle `from` of `src` (every per-particle field).
  void copy_particle(int to, const ParticleState& src, int from) {
    x[to] = src.x[from]; y[to] = src.y[from]; m[to] = src.m[from]; px[to] = src.px[from]; py[to] = src.py[from];
    R[to] = src.R[from]; V_evolved[to] = src.V_evolved[from];
  }
};

struct Primitives {
  std::vector<double> rho, u, v, p, c;
  void compute(const ParticleState& s, const Geometry& g, const TaitEOS& eos);
};

}  // namespace fvpm
