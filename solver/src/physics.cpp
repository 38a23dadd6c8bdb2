#include "fvpm/physics.hpp"
#include "fvpm/parallel.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include "fvpm/surface_tension.hpp"
#include "fvpm/timestep.hpp"
#include "fvpm/viscous.hpp"

namespace fvpm {
namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A face this small carries no flux worth its ill-conditioned normal (method.md 5.4).
constexpr double min_face_over_R = 1e-13;

}  // namespace

const char* to_string(DtLimiter l) {
  switch (l) {
    case DtLimiter::acoustic: return "acoustic";
    case DtLimiter::viscous: return "viscous";
    case DtLimiter::capillary: return "capillary";
    case DtLimiter::gravity: return "gravity";
    case DtLimiter::end_time: return "end_time";
  }
  return "?";
}

Physics::Physics(PhysicsConfig cfg, Solids solids) : cfg_(cfg), solids_(std::move(solids)) {
  if (!solids_.empty())
    throw std::invalid_argument("the flow solver has no wall or body fluxes yet: remove [[wall]] from the scene");
}

void Physics::update_neighbours(const ParticleState& s, StageWork& w) const {
  const int n = s.size();
  double rmax = 0;
  for (int i = 0; i < n; ++i) rmax = std::max(rmax, s.R[i]);
  const double skin = cfg_.skin_over_R * rmax;
  bool valid = static_cast<int>(w.x_built.size()) == n && w.nbr.size() == n;
  if (valid) {
    const double limit2 = 0.25 * skin * skin;
    for (int i = 0; i < n && valid; ++i) {
      const double dx = s.x[i] - w.x_built[i], dy = s.y[i] - w.y_built[i];
      valid = dx * dx + dy * dy <= limit2;
    }
  }
  if (valid) return;
  build_neighbours(s.x, s.y, s.R, w.nbr, skin);
  w.x_built = s.x;
  w.y_built = s.y;
  ++w.neighbour_builds;
}

void Physics::prepare(const ParticleState& s, StageWork& w, PhaseTimers& t) const {
  double t0 = now();
  update_neighbours(s, w);
  double t1 = now();
  compute_geometry(s.x, s.y, s.R, solids_, w.nbr, w.geo);
  w.prim.compute(s, w.geo, cfg_.eos);
  double t2 = now();
  t.neighbours += t1 - t0;
  t.geometry += t2 - t1;
}

void Physics::rates(const ParticleState& s, StageWork& w, Rates& r, PhaseTimers& t) const {
  const int n = s.size();
  r.resize(n);
  double t0 = now();
#pragma omp parallel for schedule(static) if (n >= parallel_min_particles)
  for (int i = 0; i < n; ++i) {  // Lagrangian transport: x_dot = u
    r.x[i] = w.prim.u[i];
    r.y[i] = w.prim.v[i];
    r.m[i] = 0.0;
    r.px[i] = cfg_.gravity() ? s.m[i] * cfg_.g.x() : 0.0;
    r.py[i] = cfg_.gravity() ? s.m[i] * cfg_.g.y() : 0.0;
  }
  add_inviscid(s, w, r);
  if (cfg_.viscous()) add_viscous(s, w, r);
  double t1 = now();
  if (cfg_.cohesion()) add_surface_tension(s, w, r);
  double t2 = now();
  t.fluxes += t1 - t0;
  t.surface_tension += t2 - t1;
}

// Interparticle AUSM+-up fluxes (method.md 2.3, 5). The flux is solved in the frame of the mean
// transport velocity of the pair; the rest of the moving-interface term,
// Delta = (gamma_ij x_j - gamma_ji x_i) - beta_ij (x_i + x_j)/2 = (gamma_ij + gamma_ji)(x_j - x_i)/2,
// is carried by the upwind state (method.md 5.4). Both pieces are antisymmetric in (i, j).
void Physics::add_inviscid(const ParticleState& s, const StageWork& w, Rates& r) const {
  const auto& P = w.prim;
  const auto& G = w.geo;
  const int n = s.size();
#pragma omp parallel for schedule(static) if (n >= parallel_min_particles)
  for (int i = 0; i < n; ++i) {
    const Vec2 ui(P.u[i], P.v[i]);
    const FaceState Li{P.rho[i], ui, P.p[i], P.c[i]};
    double dm = 0, dpx = 0, dpy = 0, dV = 0;
    for (int q = w.nbr.offset[i]; q < w.nbr.offset[i + 1]; ++q) {
      const int j = w.nbr.index[q];
      const Vec2 uj(P.u[j], P.v[j]);
      const double A = G.beta[q].norm();
      if (A > min_face_over_R * s.R[i]) {
        const Vec2 nij = G.beta[q] / A;
        const FaceState Rj{P.rho[j], uj, P.p[j], P.c[j]};
        const InterfaceFlux f = ausm_plus_up_flux(Li, Rj, nij, 0.5 * (ui + uj).dot(nij), cfg_.ausm);
        dm -= A * f.mass;
        dpx -= A * f.momentum.x();
        dpy -= A * f.momentum.y();
      }
      dV += G.gamma_ij[q].dot(uj - ui);  // corrected eq. (11), Galilean form (method.md 2.4)
      const double delta = 0.5 * (G.gamma_ij[q] + G.gamma_ji[q]).dot(uj - ui);
      const int up = delta > 0.0 ? j : i;  // i gains volume from j: it takes j's material
      dm += P.rho[up] * delta;
      dpx += P.rho[up] * P.u[up] * delta;
      dpy += P.rho[up] * P.v[up] * delta;
    }
    r.m[i] += dm;
    r.px[i] += dpx;
    r.py[i] += dpy;
    r.V[i] = dV;
  }
}

// Viscous stress at interparticle faces (method.md 6): least-squares gradients, then the
// compact face gradient; tau_ij . beta_ij is antisymmetric, so momentum is conserved.
void Physics::add_viscous(const ParticleState& s, StageWork& w, Rates& r) const {
  const auto& P = w.prim;
  const int n = s.size();
  w.grad.resize(n);
#pragma omp parallel for schedule(static) if (n >= parallel_min_particles)
  for (int i = 0; i < n; ++i) {
    GradientLSQ lsq;
    for (int q = w.nbr.offset[i]; q < w.nbr.offset[i + 1]; ++q) {
      const int j = w.nbr.index[q];
      if (!supports_overlap(s.x[j] - s.x[i], s.y[j] - s.y[i], s.R[i], s.R[j])) continue;  // skin pair
      lsq.add(Vec2(s.x[j] - s.x[i], s.y[j] - s.y[i]), Vec2(P.u[j] - P.u[i], P.v[j] - P.v[i]));
    }
    w.grad[i] = lsq.solve();
  }
#pragma omp parallel for schedule(static) if (n >= parallel_min_particles)
  for (int i = 0; i < n; ++i) {
    const Vec2 xi(s.x[i], s.y[i]), ui(P.u[i], P.v[i]);
    Vec2 f(0, 0);
    for (int q = w.nbr.offset[i]; q < w.nbr.offset[i + 1]; ++q) {
      const int j = w.nbr.index[q];
      f += viscous_face_traction(w.grad[i], w.grad[j], xi, Vec2(s.x[j], s.y[j]), ui, Vec2(P.u[j], P.v[j]),
                                 w.geo.beta[q], cfg_.mu);
    }
    r.px[i] += f.x();
    r.py[i] += f.y();
  }
}

void Physics::add_surface_tension(const ParticleState& s, StageWork& w, Rates& r) const {
  const int n = s.size();
  w.fst_x.assign(n, 0.0);
  w.fst_y.assign(n, 0.0);
  add_cohesion(s.x, s.y, s.R, w.geo, cfg_.sigma, w.fst_x, w.fst_y);
  for (int i = 0; i < n; ++i) {
    r.px[i] += w.fst_x[i];
    r.py[i] += w.fst_y[i];
  }
}

// Finite-volume acoustic limit dt <= C V_i / sum_j |beta_ij| (c_i + |u_i|) (method.md 8.3), and the
// viscous, capillary and gravity limits on the smallest particle length sqrt(V_i).
double Physics::stable_dt(const ParticleState& s, const StageWork& w, DtLimiter& limiter) const {
  const int n = s.size();
  double dt_a = std::numeric_limits<double>::infinity(), h_min = dt_a;
  for (int i = 0; i < n; ++i) {
    double area = 0;
    for (int q = w.nbr.offset[i]; q < w.nbr.offset[i + 1]; ++q) area += w.geo.beta[q].norm();
    const double speed = w.prim.c[i] + std::hypot(w.prim.u[i], w.prim.v[i]);
    if (area > 0) dt_a = std::min(dt_a, cfg_.cfl * w.geo.V[i] / (area * speed));
    h_min = std::min(h_min, std::sqrt(w.geo.V[i]));
  }
  const double rho0 = cfg_.eos.rho0;
  const double candidates[] = {dt_a, dt_viscous(rho0, h_min, cfg_.mu), dt_capillary(rho0, h_min, cfg_.sigma),
                               dt_gravity(h_min, cfg_.g.norm())};
  const DtLimiter names[] = {DtLimiter::acoustic, DtLimiter::viscous, DtLimiter::capillary, DtLimiter::gravity};
  double dt = candidates[0];
  limiter = names[0];
  for (int k = 1; k < 4; ++k)
    if (candidates[k] < dt) { dt = candidates[k]; limiter = names[k]; }
  return dt;
}

}  // namespace fvpm
