// The pressure term of a stage: interparticle AUSM+-up fluxes (flux.cpp) with the moving-interface
// remainder, and the acoustic time-step limit they set.
#include <algorithm>
#include <cmath>
#include <limits>

#include "fvpm/flux.hpp"
#include "fvpm/parallel.hpp"

namespace fvpm {
namespace {

// AUSM+-up flux of every pair once (the slot of i for j > i), in the frame of the mean transport
// velocity of the pair. Computing it from both sides would give exact negatives (flux.hpp), so
// the result is bit-identical to the two-sided loop at half the flux evaluations.
void pair_fluxes(const StageView& v, const AusmParams& prm, InviscidWork& work) {
  const Primitives& P = v.prim;
  const std::vector<Vec2>& beta = v.geo.beta;
  const NeighbourList& nbr = v.nbr;
  const std::vector<double>& pf = v.p_flux;
  const std::vector<double>& tx = v.tx;
  const std::vector<double>& ty = v.ty;
  const std::vector<double>& R = v.s.R;
  std::vector<InviscidWork::PairFlux>& flux = work.pair_flux;
  const int n = v.size();
  flux.resize(nbr.index.size());
  parallel_for(n, [&](int i) {
    const Vec2 ui(P.u[i], P.v[i]), xi_dot(tx[i], ty[i]);
    const FaceState Li{P.rho[i], ui, pf[i], P.c[i]};
    for (int q = nbr.offset[i]; q < nbr.offset[i + 1]; ++q) {
      const int j = nbr.index[q];
      if (j < i) continue;
      InviscidWork::PairFlux& out = flux[q];
      out = {};
      const double A = beta[q].norm();
      if (!(A > min_face_over_R * std::max(R[i], R[j]))) continue;
      const Vec2 nij = beta[q] / A;
      const FaceState Rj{P.rho[j], Vec2(P.u[j], P.v[j]), pf[j], P.c[j]};
      const InterfaceFlux f = ausm_plus_up_flux(Li, Rj, nij, 0.5 * (xi_dot + Vec2(tx[j], ty[j])).dot(nij), prm);
      out = {A * f.mass, A * f.momentum.x(), A * f.momentum.y()};
    }
  });
}

}  // namespace

// The fluxes come from pair_fluxes. The rest of the moving-interface term,
// Delta = (gamma_ij x_j - gamma_ji x_i) - beta_ij (x_i + x_j)/2 = (gamma_ij + gamma_ji)(x_j - x_i)/2,
// is carried by the upwind state (docs/method.md 5.4). Both pieces are antisymmetric in (i, j).
void add_inviscid(const StageView& v, const AusmParams& prm, InviscidWork& work, Rates& r) {
  pair_fluxes(v, prm, work);
  const Primitives& P = v.prim;
  const Geometry& G = v.geo;
  const NeighbourList& nbr = v.nbr;
  const std::vector<double>& tx = v.tx;
  const std::vector<double>& ty = v.ty;
  const std::vector<InviscidWork::PairFlux>& flux = work.pair_flux;
  const int n = v.size();
  parallel_for(n, [&](int i) {
    const Vec2 xi_dot(tx[i], ty[i]);
    double dm = 0, dpx = 0, dpy = 0, dV = 0;
    for (int q = nbr.offset[i]; q < nbr.offset[i + 1]; ++q) {
      const int j = nbr.index[q];
      if (j > i) {
        const InviscidWork::PairFlux& f = flux[q];
        dm -= f.m;
        dpx -= f.px;
        dpy -= f.py;
      } else {
        const InviscidWork::PairFlux& f = flux[nbr.rev[q]];
        dm -= -f.m;
        dpx -= -f.px;
        dpy -= -f.py;
      }
      const Vec2 xj_dot(tx[j], ty[j]);
      dV += G.gamma_ij[q].dot(xj_dot - xi_dot);  // corrected eq. (11), Galilean form (docs/method.md 2.4)
      const double delta = 0.5 * (G.gamma_ij[q] + G.gamma_ji[q]).dot(xj_dot - xi_dot);
      const int up = delta > 0.0 ? j : i;  // i gains volume from j: it takes j's material
      dm += P.rho[up] * delta;
      dpx += P.rho[up] * P.u[up] * delta;
      dpy += P.rho[up] * P.v[up] * delta;
    }
    r.m[i] += dm;
    r.px[i] += dpx;
    r.py[i] += dpy;
    r.V[i] = dV;
  });
}

double acoustic_dt(const StageView& v, double cfl) {
  const Geometry& G = v.geo;
  const NeighbourList& nbr = v.nbr;
  const bool solids = !v.solids.empty();
  return parallel_min(v.n_real, [&](int i) {
    double area = 0;
    for (int q = nbr.offset[i]; q < nbr.offset[i + 1]; ++q) area += G.beta[q].norm();
    if (solids)
      for (int f = G.solid_face_offset[i]; f < G.solid_face_offset[i + 1]; ++f) area += G.solid_faces[f].beta.norm();
    const double speed = v.prim.c[i] + std::hypot(v.prim.u[i], v.prim.v[i]);
    return area > 0 ? cfl * G.V[i] / (area * speed) : std::numeric_limits<double>::infinity();
  });
}

}  // namespace fvpm
