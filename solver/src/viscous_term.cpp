// Physics::add_viscous: the viscous term of a stage's momentum rates, built on the pure stress
// functions of viscous.cpp. Apart from physics.cpp, which assembles the terms, for its length.
#include "fvpm/neighbours.hpp"
#include "fvpm/parallel.hpp"
#include "fvpm/physics.hpp"
#include "fvpm/viscous.hpp"
#include "fvpm/walls.hpp"

namespace fvpm {
namespace {

// No-slip ghost point (docs/method.md 6): the wall foot point with the wall velocity, placed no
// closer than the wall-distance floor of the shear stress (docs/method.md 4.1), so a centre that
// comes very near a wall cannot make the gradient (and the explicit viscous step) blow up.
// A free-slip wall's ghost is the particle's mirror image (velocity reflected): zero normal
// derivative of the tangential velocity.
void add_wall_points(const ParticleState& s, const StageWork& w, const PhysicsConfig& cfg, int i,
                     GradientLSQ& lsq) {
  const Primitives& P = w.prim;
  for (int f = w.geo.solid_face_offset[i]; f < w.geo.solid_face_offset[i + 1]; ++f) {
    const SolidFace& face = w.geo.solid_faces[f];
    const Vec2 ub = solid_velocity(w.solids, face.solid);
    const Vec2 xi(s.x[i], s.y[i]), ui(P.u[i], P.v[i]);
    if (solid_slips(w.solids, face.solid)) {
      const Vec2 N = solid_normal_at(w.solids, face.solid, face.foot);
      lsq.add(2.0 * (face.foot - xi), -2.0 * (ui - ub).dot(N) * N);
      continue;
    }
    const double floor = cfg.wall_delta_min > 0 ? cfg.wall_delta_min : 0.25 * s.R[i];
    const Vec2 r = face.distance >= floor ? Vec2(face.foot - xi) : Vec2((face.foot - xi) * (floor / face.distance));
    lsq.add(r, ub - ui);
  }
}

// Least-squares velocity gradient of particle i from its overlapping neighbours and wall points.
Mat2 velocity_gradient(const ParticleState& s, const StageWork& w, const PhysicsConfig& cfg, int i) {
  const Primitives& P = w.prim;
  GradientLSQ lsq;
  for (int q = w.nbr.offset[i]; q < w.nbr.offset[i + 1]; ++q) {
    const int j = w.nbr.index[q];
    if (!supports_overlap(s.x[j] - s.x[i], s.y[j] - s.y[i], s.R[i], s.R[j])) continue;  // skin pair
    lsq.add(Vec2(s.x[j] - s.x[i], s.y[j] - s.y[i]), Vec2(P.u[j] - P.u[i], P.v[j] - P.v[i]));
  }
  if (!w.solids.empty()) add_wall_points(s, w, cfg, i, lsq);
  return lsq.solve();
}

// A ghost's gradient is its source's, mirrored: x -> -x and u -> -u flip du/dy and dv/dx.
void mirror_ghost_gradients(StageWork& w) {
  for (std::size_t k = 0; k < w.ghost_src.size(); ++k) {
    Mat2 G = w.grad[w.ghost_src[k]];
    G(0, 1) = -G(0, 1);
    G(1, 0) = -G(1, 0);
    w.grad[w.n_real + k] = G;
  }
}

// Sum of the viscous tractions on the interparticle faces of particle i.
Vec2 face_tractions(const ParticleState& s, const StageWork& w, double mu, int i) {
  const Primitives& P = w.prim;
  const Vec2 xi(s.x[i], s.y[i]), ui(P.u[i], P.v[i]);
  Vec2 f(0, 0);
  for (int q = w.nbr.offset[i]; q < w.nbr.offset[i + 1]; ++q) {
    const int j = w.nbr.index[q];
    f += viscous_face_traction(w.grad[i], w.grad[j], xi, Vec2(s.x[j], s.y[j]), ui, Vec2(P.u[j], P.v[j]),
                               w.geo.beta[q], mu);
  }
  return f;
}

}  // namespace

// Viscous stress at interparticle faces (docs/method.md 6): least-squares gradients, then the
// compact face gradient; tau_ij . beta_ij is antisymmetric, so momentum is conserved.
void Physics::add_viscous(const ParticleState& s, StageWork& w, Rates& r) const {
  const int n = s.size();
  w.grad.resize(n);
#pragma omp parallel for schedule(static) if (n >= parallel_min_particles)
  for (int i = 0; i < n; ++i) w.grad[i] = velocity_gradient(s, w, cfg_, i);
  if (cfg_.mirror.enabled) mirror_ghost_gradients(w);
#pragma omp parallel for schedule(static) if (n >= parallel_min_particles)
  for (int i = 0; i < n; ++i) {
    const Vec2 f = face_tractions(s, w, cfg_.mu, i);
    r.px[i] += f.x();
    r.py[i] += f.y();
  }
}

}  // namespace fvpm
