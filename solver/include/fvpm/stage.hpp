#pragma once
// What the terms of one Runge-Kutta stage share: the view of the stage every term reads, and the
// rates every term adds to. Each term (flux.hpp, viscous.hpp, walls.hpp, surface_tension.hpp,
// hydrostatic.hpp, shifting.hpp, angular_momentum.hpp) keeps its parameters, its time-step limit
// and its own scratch next to its pair, face or vertex functions; physics.hpp assembles them.
#include <vector>

#include "fvpm/geometry.hpp"
#include "fvpm/mirror.hpp"
#include "fvpm/neighbours.hpp"
#include "fvpm/particles.hpp"
#include "fvpm/solids.hpp"

namespace fvpm {

// Time derivatives of the conserved state.
struct Rates {
  std::vector<double> x, y, m, px, py, V;
  std::vector<double> body;  // d/dt of ParticleState::body
  void resize(int n, int n_body) {
    x.resize(n); y.resize(n); m.resize(n); px.resize(n); py.resize(n); V.resize(n); body.assign(n_body, 0.0);
  }
};

// A stage as the terms read it: what Physics::prepare computed, the transport velocity, and the
// pressure the fluxes see (with gravity add_gravity writes it, the first term, before any reader).
// With symmetry lines every per-particle array has the extended size: the n_real real particles
// first, then the mirror ghosts (mirror.hpp).
struct StageView {
  const ParticleState& s;
  const NeighbourList& nbr;
  const Geometry& geo;
  const Primitives& prim;
  const Solids& solids;               // discs at the stage's body positions
  const std::vector<double>& tx;      // transport velocity x_dot: prim.u, or u corrected
  const std::vector<double>& ty;
  const std::vector<double>& p_flux;  // the pressure the fluxes see: prim.p, or p - p_h with gravity
  int n_real;
  const MirrorGhosts& ghosts;  // empty without a symmetry line
  int size() const { return s.size(); }
  // Whether the centres move with the fluid velocity (no shifting, no solids).
  bool lagrangian() const { return &tx == &prim.u; }
};

// A face this small carries no flux worth its ill-conditioned normal (docs/method.md 5.4).
constexpr double min_face_over_R = 1e-13;

}  // namespace fvpm
