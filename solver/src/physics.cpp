// Physics: one stage's neighbours, geometry and primitives, and the assembly of its rates. The
// transport velocity and the viscous term live in transport_velocity.cpp and viscous_term.cpp.
#include "fvpm/physics.hpp"
#include "fvpm/parallel.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "fvpm/mirror.hpp"
#include "fvpm/surface_tension.hpp"
#include "fvpm/timestep.hpp"
#include "fvpm/viscous.hpp"
#include "fvpm/walls.hpp"

#include <fmt/format.h>
#include <omp.h>

namespace fvpm {
namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A face this small carries no flux worth its ill-conditioned normal (docs/method.md 5.4).
constexpr double min_face_over_R = 1e-13;

// Fastest solid: the discs' velocities (ParticleState::body, 4 numbers a disc); walls are fixed.
double max_body_speed(const ParticleState& s) {
  double speed = 0.0;
  for (std::size_t k = 0; k + 3 < s.body.size(); k += 4) speed = std::max(speed, std::hypot(s.body[k + 2], s.body[k + 3]));
  return speed;
}

}  // namespace

const char* to_string(DtLimiter l) {
  switch (l) {
    case DtLimiter::acoustic: return "acoustic";
    case DtLimiter::viscous: return "viscous";
    case DtLimiter::capillary: return "capillary";
    case DtLimiter::gravity: return "gravity";
    case DtLimiter::body: return "body";
    case DtLimiter::end_time: return "end_time";
  }
  return "?";
}

SolidCrossingError::SolidCrossingError(int particle_, int solid_, Vec2 x_, double distance_)
    : std::runtime_error(fmt::format("particle {} at ({:.9g}, {:.9g}) reached solid {} (signed distance {:.3g} m): "
                                     "a particle centre may not cross a wall",
                                     particle_, x_.x(), x_.y(), solid_, distance_)),
      particle(particle_), solid(solid_), x(x_), distance(distance_) {}

// Gravity always runs about a hydrostatic state; without a datum from the caller it is at 0.
Physics::Physics(PhysicsConfig cfg, Solids solids) : cfg_(cfg), solids_(std::move(solids)) {
  if (cfg_.gravity() && !cfg_.hydro.enabled()) cfg_.hydro = Hydrostatic(cfg_.eos, cfg_.g, 0.0);
}

std::vector<double> initial_body_state(const Solids& solids) {
  std::vector<double> b;
  for (const Disc& d : solids.discs)
    for (double v : {d.centre.x(), d.centre.y(), d.velocity.x(), d.velocity.y()}) b.push_back(v);
  return b;
}

// The solids as this stage sees them: every disc at the position and velocity of the state.
void Physics::stage_solids(const ParticleState& s, StageWork& w) const {
  w.solids = solids_;
  if (s.body.empty()) return;
  for (std::size_t k = 0; k < w.solids.discs.size(); ++k) {
    Disc& d = w.solids.discs[k];
    d.centre = Vec2(s.body[4 * k], s.body[4 * k + 1]);
    d.velocity = Vec2(s.body[4 * k + 2], s.body[4 * k + 3]);
  }
}

void Physics::check_centres(const ParticleState& s, const Solids& solids) const {
  const CentreInSolid c = first_centre_in_solid(solids, s.x, s.y);
  if (c.solid < 0) return;
  const Vec2 xi(s.x[c.particle], s.y[c.particle]);
  throw SolidCrossingError(c.particle, c.solid, xi, fluid_distance(solids, c.solid, xi));
}

namespace {

// The smallest and largest support radii (min and max are exact and order-free: the same for any
// thread count). The largest sets the ghost band; the smallest the Verlet skin, because on a graded
// lattice a skin of the largest radius would fill each fine particle's list with ~85 candidates
// instead of ~13 (4 levels: R_max = 16 R_min), and geometry and fluxes scan every candidate.
struct RadiusRange {
  double min, max;
};
RadiusRange radius_range(const ParticleState& s) {
  const int n = s.size();
  double rmin = std::numeric_limits<double>::infinity(), rmax = 0;
#pragma omp parallel for schedule(static) reduction(min : rmin) reduction(max : rmax) if (n >= parallel_min_particles)
  for (int i = 0; i < n; ++i) {
    rmin = std::min(rmin, s.R[i]);
    rmax = std::max(rmax, s.R[i]);
  }
  return {rmin, rmax};
}

// Whether particles 0..n-1 of s moved at most half the skin since (xb, yb), the positions at the
// last neighbour-list build (&& is exact and order-free).
bool within_half_skin(const ParticleState& s, const std::vector<double>& xb, const std::vector<double>& yb, int n,
                      double skin) {
  bool valid = true;
  const double limit2 = 0.25 * skin * skin;
#pragma omp parallel for schedule(static) reduction(&& : valid) if (n >= parallel_min_particles)
  for (int i = 0; i < n; ++i) {
    const double dx = s.x[i] - xb[i], dy = s.y[i] - yb[i];
    valid = valid && dx * dx + dy * dy <= limit2;
  }
  return valid;
}

}  // namespace

// The real particles plus their mirror ghosts (mirror.hpp). The ghost sources are chosen anew
// only when the neighbour list has to be rebuilt anyway (a real particle moved more than half the
// skin), so the ghost count and order stay fixed between builds and the list stays valid. A
// source within band = 2 R_max + skin of the line covers every pair that can form before then.
const ParticleState& Physics::with_ghosts(const ParticleState& real, StageWork& w) const {
  // A particle that crossed the line within the step is, in the whole scene, its mirror partner
  // coming the other way (FVPM supports pass through each other): the stage uses its mirror
  // image, and rates() mirrors its rates back (w.folded).
  const double x0 = cfg_.mirror.x;
  w.folded.clear();
  for (int i = 0; i < real.size(); ++i)
    if (real.x[i] < x0) w.folded.push_back(i);
  const ParticleState* src = &real;
  if (!w.folded.empty()) {
    w.fold = real;
    fold_across_mirror(w.fold, x0);
    src = &w.fold;
  }
  const ParticleState& s = *src;
  const int n = s.size();
  const RadiusRange radii = radius_range(s);
  const double rmax = radii.max, skin = cfg_.skin_over_R * radii.min;
  const bool valid = w.n_real == n && w.x_built.size() == static_cast<std::size_t>(n) + w.ghost_src.size() &&
                     within_half_skin(s, w.x_built, w.y_built, n, skin);
  if (!valid) {
    select_ghost_sources(s, x0, 2.0 * rmax + skin, w.ghost_src);
    w.x_built.clear();  // forces the rebuild in update_neighbours
  }
  w.n_real = n;
  extend_with_ghosts(s, x0, w.ghost_src, w.ext);
  return w.ext;
}

void Physics::update_neighbours(const ParticleState& s, StageWork& w) const {
  const int n = s.size();
  const double skin = cfg_.skin_over_R * radius_range(s).min;
  const bool built_near = static_cast<int>(w.x_built.size()) == n && within_half_skin(s, w.x_built, w.y_built, n, skin);
  if (built_near && w.nbr.size() == n) return;
  if (built_near) {
    // A restart: the list of the run's last build, from the positions it was built from
    // (checkpoint.hpp, block NBRS), so the continued run holds the very list it had.
    build_neighbours(w.x_built, w.y_built, s.R, w.nbr, skin);
    return;
  }
  build_neighbours(s.x, s.y, s.R, w.nbr, skin);
  w.x_built = s.x;
  w.y_built = s.y;
  ++w.neighbour_builds;
}

void Physics::prepare(const ParticleState& real, StageWork& w, PhaseTimers& t) const {
  double t0 = now();
  const ParticleState& s = cfg_.mirror.enabled ? with_ghosts(real, w) : real;
  w.n_real = real.size();
  update_neighbours(s, w);
  double t1 = now();
  stage_solids(s, w);
  if (!w.solids.empty()) check_centres(s, w.solids);
  GeometryOptions opt;
  opt.check_centres = false;  // just done, with the diagnosis of a run that went unstable
  compute_geometry(s.x, s.y, s.R, w.solids, w.nbr, w.geo, opt);
  if (cfg_.mirror.enabled) copy_to_ghosts(w.geo.V, w.n_real, w.ghost_src);
  w.prim.compute(s, w.geo, cfg_.eos);
  double t2 = now();
  t.neighbours += t1 - t0;
  t.geometry += t2 - t1;
}

// With a symmetry line the rates are those of the extended cloud that prepare() built; the
// ghosts' entries are computed (they complete their real neighbours' sums) and then not used.
void Physics::rates(const ParticleState& real, StageWork& w, Rates& r, PhaseTimers& t) const {
  const ParticleState& s = cfg_.mirror.enabled ? w.ext : real;
  const int n = s.size();
  r.resize(n, static_cast<int>(s.body.size()));
  double t0 = now();
  // Transport velocity: Lagrangian x_dot = u, except shifting and the wall-approach correction.
  const std::vector<double>* tx = &w.prim.u;
  const std::vector<double>* ty = &w.prim.v;
  if (!w.solids.empty() || cfg_.shifting()) {
    transport_velocity(s, w);
    tx = &w.xdot;
    ty = &w.ydot;
  }
#pragma omp parallel for schedule(static) if (n >= parallel_min_particles)
  for (int i = 0; i < n; ++i) {
    r.x[i] = (*tx)[i];
    r.y[i] = (*ty)[i];
    r.m[i] = 0.0;
    r.px[i] = 0.0;
    r.py[i] = 0.0;
  }
  if (cfg_.gravity()) add_gravity(s, w, r);
  w.f_int_x = r.px;  // what the interparticle terms add to these is internal
  w.f_int_y = r.py;
  add_inviscid(s, w, *tx, *ty, r);
  if (cfg_.viscous()) add_viscous(s, w, r);
  for (int i = 0; i < n; ++i) {
    w.f_int_x[i] = r.px[i] - w.f_int_x[i];
    w.f_int_y[i] = r.py[i] - w.f_int_y[i];
  }
  if (!w.solids.empty()) add_walls(s, w, *tx, *ty, r);
  double t1 = now();
  if (cfg_.cohesion()) add_surface_tension(s, w, r);
  if (!s.body.empty()) body_rates(w, r);
  double t2 = now();
  remove_internal_torque(s, w, *tx, *ty, r);
  for (int i : w.folded) {  // back to the frame of the particle that crossed the line (with_ghosts)
    r.x[i] = -r.x[i];
    r.px[i] = -r.px[i];
  }
  t.fluxes += (t1 - t0) + (now() - t2);
  t.surface_tension += t2 - t1;
}

// The internal terms' net torque per connected region, removed by a rigid rotation field
// (angular_momentum.hpp, docs/method.md 2.6). Internal: the interparticle fluxes, the remainder,
// the viscous tractions (f_int, from rates()), cohesion, and the torque sum (x_dot_i - u_i) x p_i
// of a transport velocity other than u, which is the interparticle exchange's kinematic part.
// Gravity is external. A region with a particle on a wall or disc is left as it is: a rigid
// rotation is not a motion the solid allows, whose reaction would take up the field's normal
// part and leave a net tangential force (a 15 deg film on a wall drifts 0.16 L sideways).
void Physics::remove_internal_torque(const ParticleState& s, StageWork& w, const std::vector<double>& tx,
                                     const std::vector<double>& ty, Rates& r) const {
  const int n = s.size();
  find_regions(s.x, s.y, s.R, w.nbr, w.n_real, w.regions);
  const std::vector<std::int32_t>& faces = w.geo.solid_face_offset;
  for (int i = 0; i < w.n_real; ++i)
    if (faces[i + 1] > faces[i]) w.regions.closed[w.regions.label[i]] = 0;
  if (cfg_.cohesion())
    for (int i = 0; i < n; ++i) {
      w.f_int_x[i] += w.fst_x[i];
      w.f_int_y[i] += w.fst_y[i];
    }
  const std::vector<double>* tau = nullptr;
  if (&tx != &w.prim.u) {
    w.tau_transport.resize(n);
    for (int i = 0; i < n; ++i)
      w.tau_transport[i] = (tx[i] - w.prim.u[i]) * s.py[i] - (ty[i] - w.prim.v[i]) * s.px[i];
    tau = &w.tau_transport;
  }
  fvpm::remove_internal_torque(w.regions, s.x, s.y, s.m, w.f_int_x, w.f_int_y, tau, r.px, r.py, w.region_moments);
}

// AUSM+-up flux of every pair once (the slot of i for j > i), in the frame of the mean transport
// velocity of the pair. Computing it from both sides would give exact negatives (flux.hpp), so
// the result is bit-identical to the two-sided loop at half the flux evaluations.
void Physics::pair_fluxes(const ParticleState& s, StageWork& w, const std::vector<double>& tx,
                          const std::vector<double>& ty) const {
  const auto& P = w.prim;
  const auto& G = w.geo;
  const int n = s.size();
  const std::vector<double>& pf = cfg_.gravity() ? w.p_flux : P.p;
  w.pair_flux.resize(w.nbr.index.size());
#pragma omp parallel for schedule(static) if (n >= parallel_min_particles)
  for (int i = 0; i < n; ++i) {
    const Vec2 ui(P.u[i], P.v[i]), xi_dot(tx[i], ty[i]);
    const FaceState Li{P.rho[i], ui, pf[i], P.c[i]};
    for (int q = w.nbr.offset[i]; q < w.nbr.offset[i + 1]; ++q) {
      const int j = w.nbr.index[q];
      if (j < i) continue;
      StageWork::PairFlux& out = w.pair_flux[q];
      out = {};
      const double A = G.beta[q].norm();
      if (!(A > min_face_over_R * std::max(s.R[i], s.R[j]))) continue;
      const Vec2 nij = G.beta[q] / A;
      const FaceState Rj{P.rho[j], Vec2(P.u[j], P.v[j]), pf[j], P.c[j]};
      const InterfaceFlux f =
          ausm_plus_up_flux(Li, Rj, nij, 0.5 * (xi_dot + Vec2(tx[j], ty[j])).dot(nij), cfg_.ausm);
      out = {A * f.mass, A * f.momentum.x(), A * f.momentum.y()};
    }
  }
}

// Interparticle AUSM+-up fluxes (docs/method.md 2.3, 5) from pair_fluxes. The rest of the
// moving-interface term, Delta = (gamma_ij x_j - gamma_ji x_i) - beta_ij (x_i + x_j)/2 =
// (gamma_ij + gamma_ji)(x_j - x_i)/2, is carried by the upwind state (docs/method.md 5.4). Both pieces
// are antisymmetric in (i, j). tx, ty: transport velocities x_dot (u, or u corrected near walls).
void Physics::add_inviscid(const ParticleState& s, StageWork& w, const std::vector<double>& tx,
                           const std::vector<double>& ty, Rates& r) const {
  pair_fluxes(s, w, tx, ty);
  const auto& P = w.prim;
  const auto& G = w.geo;
  const int n = s.size();
#pragma omp parallel for schedule(static) if (n >= parallel_min_particles)
  for (int i = 0; i < n; ++i) {
    const Vec2 xi_dot(tx[i], ty[i]);
    double dm = 0, dpx = 0, dpy = 0, dV = 0;
    for (int q = w.nbr.offset[i]; q < w.nbr.offset[i + 1]; ++q) {
      const int j = w.nbr.index[q];
      if (j > i) {
        const StageWork::PairFlux& f = w.pair_flux[q];
        dm -= f.m;
        dpx -= f.px;
        dpy -= f.py;
      } else {
        const StageWork::PairFlux& f = w.pair_flux[w.nbr.rev[q]];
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
  }
}

// Wall terms (docs/method.md 2.3, 4.1), per solid face (i, b): pressure -p_b beta_ib from AUSM+-up
// against the mirror state, no mass flux (impermeable), the no-slip shear force when viscous, and
// the wall term beta_ib . (u_b - u_i) of the corrected volume equation (docs/method.md 2.4). Each
// particle writes only its own rates; the force of each face is kept for the body's reaction.
void Physics::add_walls(const ParticleState& s, StageWork& w, const std::vector<double>& tx,
                        const std::vector<double>& ty, Rates& r) const {
  const auto& P = w.prim;
  const auto& G = w.geo;
  const int n = s.size();
  const std::vector<double>& pf = cfg_.gravity() ? w.p_flux : P.p;
  w.face_force.assign(G.solid_faces.size(), Vec2(0, 0));
#pragma omp parallel for schedule(static) if (n >= parallel_min_particles)
  for (int i = 0; i < n; ++i) {
    const int f0 = G.solid_face_offset[i], f1 = G.solid_face_offset[i + 1];
    if (f0 == f1) continue;
    const Vec2 ui(P.u[i], P.v[i]);
    const FaceState Li{P.rho[i], ui, pf[i], P.c[i]};
    Vec2 f(0, 0);
    double dV = 0;
    for (int q = f0; q < f1; ++q) {
      const SolidFace& face = G.solid_faces[q];
      const double A = face.beta.norm();
      if (!(A > min_face_over_R * s.R[i])) continue;
      const Vec2 ub = solid_velocity(w.solids, face.solid);
      Vec2 fq = wall_pressure_force(Li, face.beta, ub, cfg_.ausm);
      if (cfg_.viscous() && !solid_slips(w.solids, face.solid)) {
        const double floor = cfg_.wall_delta_min > 0 ? cfg_.wall_delta_min : 0.25 * s.R[i];
        fq += wall_traction(ui, ub, face.beta / A, std::max(face.distance, floor), A, cfg_.mu);
      }
      w.face_force[q] = fq;
      f += fq;
      dV += face.beta.dot(ub - Vec2(tx[i], ty[i]));
    }
    r.px[i] += f.x();
    r.py[i] += f.y();
    r.V[i] += dV;
  }
}

// Gravity about the hydrostatic state (hydrostatic.hpp): p' = p - p_h for the fluxes, the body
// force (m_i - rho_h(x_i) V_i) g, and the hydrostatic pressure on the exposed arcs, the part of
// the free-surface term -p_ambient E_i (p_ambient = 0) that the split leaves.
void Physics::add_gravity(const ParticleState& s, StageWork& w, Rates& r) const {
  const Hydrostatic& h = cfg_.hydro;
  const Vec2 g = cfg_.g;
  const int n = s.size();
  w.p_flux.resize(n);
#pragma omp parallel for schedule(static) if (n >= parallel_min_particles)
  for (int i = 0; i < n; ++i) {
    const Vec2 xi(s.x[i], s.y[i]);
    const double ph = h.pressure(xi);
    w.p_flux[i] = w.prim.p[i] - ph;
    const double excess = s.m[i] - cfg_.eos.density(ph) * w.geo.V[i];
    r.px[i] += excess * g.x();
    r.py[i] += excess * g.y();
  }
  for (const ExposedArc& a : w.geo.arcs) {
    const Vec2 f = h.arc_force(Vec2(s.x[a.i], s.y[a.i]), s.R[a.i], a.theta_a, a.theta_b);
    r.px[a.i] += f.x();
    r.py[a.i] += f.y();
  }
}

// Rigid discs (docs/method.md 4.2): the reaction of every solid face and of the capillary forces at
// the disc's contact points (the part F_c - F_i the particle does not keep, surface_tension.hpp),
// plus, with gravity, the hydrostatic pressure the split took out of the faces (p_h at the foot
// point). Serial sums in face order: the same result on any number of threads.
void Physics::body_rates(StageWork& w, Rates& r) const {
  const Solids& solids = w.solids;
  w.body_force.assign(solids.discs.size(), Vec2(0, 0));
  // Real particles only: with a symmetry line this is the force on the modelled half of the body.
  for (std::size_t q = 0; q < w.geo.solid_faces.size(); ++q) {
    const SolidFace& face = w.geo.solid_faces[q];
    const int k = solids.disc_index(face.solid);
    if (k < 0 || face.i >= w.n_real) continue;
    Vec2 F = -w.face_force[q];
    if (cfg_.gravity()) F += cfg_.hydro.pressure(face.foot) * face.beta;
    w.body_force[k] += F;
  }
  if (cfg_.cohesion())
    for (const ContactPoint& c : w.st.contacts) {
      const int k = solids.disc_index(c.solid);
      if (k >= 0 && c.i < w.n_real) w.body_force[k] += c.F_c - c.F;
    }
  for (std::size_t k = 0; k < solids.discs.size(); ++k) {
    const Disc& d = solids.discs[k];
    r.body[4 * k] = d.velocity.x();
    r.body[4 * k + 1] = d.velocity.y();
    if (!d.dynamic()) continue;
    const Vec2 a = cfg_.g + w.body_force[k] / d.mass;
    r.body[4 * k + 2] = d.vertical_only ? 0.0 : a.x();
    r.body[4 * k + 3] = a.y();
  }
}

void Physics::add_surface_tension(const ParticleState& s, StageWork& w, Rates& r) const {
  const int n = s.size();
  w.fst_x.assign(n, 0.0);
  w.fst_y.assign(n, 0.0);
  fvpm::add_surface_tension(s.x, s.y, s.R, w.geo, w.solids, cfg_.sigma, w.st, w.fst_x, w.fst_y);
#pragma omp parallel for schedule(static) if (n >= parallel_min_particles)
  for (int i = 0; i < n; ++i) {
    r.px[i] += w.fst_x[i];
    r.py[i] += w.fst_y[i];
  }
}

// Finite-volume acoustic limit dt <= C V_i / sum_j |beta_ij| (c_i + |u_i|) (docs/method.md 8.3), and the
// viscous, capillary and gravity limits on the smallest particle length sqrt(V_i).
// The minima are taken per thread over a static block and then over the threads in order, with
// std::min throughout (which, like the serial loop, never takes a NaN): a minimum does not
// depend on the order, so dt is the same for any thread count.
double Physics::stable_dt(const ParticleState& s, const StageWork& w, DtLimiter& limiter) const {
  const int n = s.size();
  constexpr double inf = std::numeric_limits<double>::infinity();
  const int nthreads = n >= parallel_min_particles ? omp_get_max_threads() : 1;
  std::vector<double> dt_of_thread(nthreads, inf), h_of_thread(nthreads, inf);
#pragma omp parallel num_threads(nthreads) if (nthreads > 1)
  {
    double dt_t = inf, h_t = inf;
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) {
      double area = 0;
      for (int q = w.nbr.offset[i]; q < w.nbr.offset[i + 1]; ++q) area += w.geo.beta[q].norm();
      if (!w.solids.empty())
        for (int f = w.geo.solid_face_offset[i]; f < w.geo.solid_face_offset[i + 1]; ++f)
          area += w.geo.solid_faces[f].beta.norm();
      const double speed = w.prim.c[i] + std::hypot(w.prim.u[i], w.prim.v[i]);
      if (area > 0) dt_t = std::min(dt_t, cfg_.cfl * w.geo.V[i] / (area * speed));
      h_t = std::min(h_t, std::sqrt(w.geo.V[i]));
    }
    dt_of_thread[omp_get_thread_num()] = dt_t;
    h_of_thread[omp_get_thread_num()] = h_t;
  }
  double dt_a = inf, h_min = inf;
  for (int k = 0; k < nthreads; ++k) {
    dt_a = std::min(dt_a, dt_of_thread[k]);
    h_min = std::min(h_min, h_of_thread[k]);
  }
  const double rho0 = cfg_.eos.rho0;
  const double candidates[] = {dt_a, dt_viscous(rho0, h_min, cfg_.mu), dt_capillary(rho0, h_min, cfg_.sigma),
                               dt_gravity(h_min, cfg_.g.norm()), dt_body(h_min, cfg_.cfl, max_body_speed(s))};
  const DtLimiter names[] = {DtLimiter::acoustic, DtLimiter::viscous, DtLimiter::capillary, DtLimiter::gravity,
                             DtLimiter::body};
  double dt = candidates[0];
  limiter = names[0];
  for (int k = 1; k < 5; ++k)
    if (candidates[k] < dt) { dt = candidates[k]; limiter = names[k]; }
  return dt;
}

}  // namespace fvpm
