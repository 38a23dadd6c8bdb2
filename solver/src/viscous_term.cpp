// The viscous term of a stage's momentum rates, built on the pure stress functions of
// viscous.cpp, and its time-step limit.
#include <limits>

#include "fvpm/neighbours.hpp"
#include "fvpm/parallel.hpp"
#include "fvpm/viscous.hpp"

namespace fvpm {
namespace {

// No-slip ghost point (docs/method.md 6): the wall foot point with the wall velocity, placed no
// closer than the wall-distance floor of the shear stress (docs/method.md 4.1), so a centre that
// comes very near a wall cannot make the gradient (and the explicit viscous step) blow up.
// A free-slip wall's ghost is the particle's mirror image (velocity reflected): zero normal
// derivative of the tangential velocity.
void add_wall_points(const StageView& v, const ViscousParams& prm, int i, GradientLSQ& lsq) {
  const ParticleState& s = v.s;
  const Primitives& P = v.prim;
  for (int f = v.geo.solid_face_offset[i]; f < v.geo.solid_face_offset[i + 1]; ++f) {
    const SolidFace& face = v.geo.solid_faces[f];
    const Vec2 ub = solid_velocity(v.solids, face.solid);
    const Vec2 xi(s.x[i], s.y[i]), ui(P.u[i], P.v[i]);
    if (solid_slips(v.solids, face.solid)) {
      const Vec2 N = solid_normal_at(v.solids, face.solid, face.foot);
      lsq.add(2.0 * (face.foot - xi), -2.0 * (ui - ub).dot(N) * N);
      continue;
    }
    const double floor = prm.wall_delta_min > 0 ? prm.wall_delta_min : 0.25 * s.R[i];
    const Vec2 r = face.distance >= floor ? Vec2(face.foot - xi) : Vec2((face.foot - xi) * (floor / face.distance));
    lsq.add(r, ub - ui);
  }
}

// Least-squares velocity gradient of particle i from its overlapping neighbours and wall points.
Mat2 velocity_gradient(const StageView& v, const ViscousParams& prm, int i) {
  const ParticleState& s = v.s;
  const Primitives& P = v.prim;
  const NeighbourList& nbr = v.nbr;
  GradientLSQ lsq;
  const int q_end = nbr.offset[i + 1];  // read once: the call in the loop could, to the compiler, change it
  for (int q = nbr.offset[i]; q < q_end; ++q) {
    const int j = nbr.index[q];
    if (!supports_overlap(s.x[j] - s.x[i], s.y[j] - s.y[i], s.R[i], s.R[j])) continue;  // skin pair
    lsq.add(Vec2(s.x[j] - s.x[i], s.y[j] - s.y[i]), Vec2(P.u[j] - P.u[i], P.v[j] - P.v[i]));
  }
  if (!v.solids.empty()) add_wall_points(v, prm, i, lsq);
  return lsq.solve();
}

// A ghost's gradient is its source's, mirrored: across x, x -> -x and u -> -u flip du/dy and
// dv/dx; across y, y -> -y and v -> -v flip them too. A corner image flips them twice: it keeps
// them. The diagonal stays under either.
void mirror_ghost_gradients(const StageView& v, std::vector<Mat2>& grad) {
  for (std::size_t k = 0; k < v.ghosts.size(); ++k) {
    Mat2 G = grad[v.ghosts.src[k]];
    if (v.ghosts.across[k] != (across_x | across_y)) {
      G(0, 1) = -G(0, 1);
      G(1, 0) = -G(1, 0);
    }
    grad[v.n_real + k] = G;
  }
}

// Sum of the viscous tractions on the interparticle faces of particle i.
Vec2 face_tractions(const StageView& v, const std::vector<Mat2>& grad, double mu, int i) {
  const ParticleState& s = v.s;
  const Primitives& P = v.prim;
  const NeighbourList& nbr = v.nbr;
  const std::vector<Vec2>& beta = v.geo.beta;
  const Vec2 xi(s.x[i], s.y[i]), ui(P.u[i], P.v[i]);
  Vec2 f(0, 0);
  const int q_end = nbr.offset[i + 1];  // read once: the call in the loop could, to the compiler, change it
  for (int q = nbr.offset[i]; q < q_end; ++q) {
    const int j = nbr.index[q];
    f += viscous_face_traction(grad[i], grad[j], xi, Vec2(s.x[j], s.y[j]), ui, Vec2(P.u[j], P.v[j]), beta[q], mu);
  }
  return f;
}

}  // namespace

// Least-squares gradients, then the compact face gradient; tau_ij . beta_ij is antisymmetric, so
// momentum is conserved.
void add_viscous(const StageView& v, const ViscousParams& prm, ViscousWork& work, Rates& r) {
  const int n = v.size();
  work.grad.resize(n);
  parallel_for(n, [&](int i) { work.grad[i] = velocity_gradient(v, prm, i); });
  mirror_ghost_gradients(v, work.grad);
  parallel_for(n, [&](int i) {
    const Vec2 f = face_tractions(v, work.grad, prm.mu, i);
    r.px[i] += f.x();
    r.py[i] += f.y();
  });
}

double dt_viscous(double rho, double dx, double mu, double C_v) {
  if (!(mu > 0.0)) return std::numeric_limits<double>::infinity();
  return C_v * rho * dx * dx / mu;
}

}  // namespace fvpm
