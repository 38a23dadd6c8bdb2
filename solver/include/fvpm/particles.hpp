#pragma once
// Particle state, structure of arrays. The conserved variables are integrated; primitives are
// derived from them and the stage geometry (V from the exact geometry every stage, method.md 8.2 B).
#include <vector>

#include "fvpm/eos.hpp"
#include "fvpm/geometry.hpp"

namespace fvpm {

struct ParticleState {
  std::vector<double> x, y;    // centres [m]
  std::vector<double> m;       // mass per unit depth [kg/m]
  std::vector<double> px, py;  // momentum per unit depth [kg/s]
  std::vector<double> R;       // support radius [m] (constant in time)
  int size() const { return static_cast<int>(x.size()); }
  void resize(int n) { x.resize(n); y.resize(n); m.resize(n); px.resize(n); py.resize(n); R.resize(n); }
};

struct Primitives {
  std::vector<double> rho, u, v, p, c;
  void compute(const ParticleState& s, const Geometry& g, const TaitEOS& eos);
};

}  // namespace fvpm
