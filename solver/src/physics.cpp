// Physics: one stage's neighbours, geometry and primitives, the terms in their order, and the
// combination of their time-step limits. The terms themselves are in their own files.
#include "fvpm/physics.hpp"
#include "fvpm/parallel.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace fvpm {
namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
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
  GravityParams& g = cfg_.gravity;
  if (g.enabled() && !g.hydro.enabled()) g.hydro = Hydrostatic(cfg_.eos, g.g, 0.0);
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

// The smallest support radius (a minimum is exact and order-free: the same for any thread count)
// sets the Verlet skin, because on a graded lattice a skin of the largest radius would fill each
// fine particle's list with ~85 candidates instead of ~13 (4 levels: R_max = 16 R_min), and
// geometry and fluxes scan every candidate.
double smallest_radius(const ParticleState& s) {
  return parallel_min(s.size(), [&](int i) { return s.R[i]; });
}

// Whether particles 0..n-1 of s moved at most half the skin since (xb, yb), the positions at the
// last neighbour-list build: none is the first to have moved further.
bool within_half_skin(const ParticleState& s, const std::vector<double>& xb, const std::vector<double>& yb, int n,
                      double skin) {
  const double limit2 = 0.25 * skin * skin;
  return parallel_first(n, [&](int i) {
           const double dx = s.x[i] - xb[i], dy = s.y[i] - yb[i];
           return !(dx * dx + dy * dy <= limit2);
         }) == n;
}

}  // namespace

// The real particles plus their mirror ghosts (mirror.hpp). The ghost sources are chosen anew
// only when the neighbour list has to be rebuilt anyway (a real particle moved more than half the
// skin), so the ghost count and order stay fixed between builds and the list stays valid: the
// sources are those whose images can meet a real support before then (select_ghost_sources).
const ParticleState& Physics::with_ghosts(const ParticleState& real, StageWork& w) const {
  // A particle that crossed a line within the step is, in the whole scene, its mirror partner
  // coming the other way (FVPM supports pass through each other): the stage uses its mirror
  // image, and rates() mirrors its rates back (w.folded).
  const SymmetryLines& lines = cfg_.mirror;
  w.folded.clear();
  w.folded_across.clear();
  for (int i = 0; i < real.size(); ++i)
    if (const Reflection r = lines.crossed(real.x[i], real.y[i])) {
      w.folded.push_back(i);
      w.folded_across.push_back(r);
    }
  const ParticleState* src = &real;
  if (!w.folded.empty()) {
    w.fold = real;
    fold_across_mirror(w.fold, lines);
    src = &w.fold;
  }
  const ParticleState& s = *src;
  const int n = s.size();
  const double skin = cfg_.skin_over_R * smallest_radius(s);
  const bool valid = w.n_real == n && w.x_built.size() == static_cast<std::size_t>(n) + w.ghosts.size() &&
                     within_half_skin(s, w.x_built, w.y_built, n, skin);
  if (!valid) {
    select_ghost_sources(s, lines, skin, w.ghosts);
    w.x_built.clear();  // forces the rebuild in update_neighbours
  }
  w.n_real = n;
  extend_with_ghosts(s, lines, w.ghosts, w.ext);
  return w.ext;
}

void Physics::update_neighbours(const ParticleState& s, StageWork& w) const {
  const int n = s.size();
  const double skin = cfg_.skin_over_R * smallest_radius(s);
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
  if (cfg_.mirror.enabled) copy_to_ghosts(w.geo.V, w.n_real, w.ghosts);
  w.prim.compute(s, w.geo, cfg_.eos);
  double t2 = now();
  t.neighbours += t1 - t0;
  t.geometry += t2 - t1;
}

StageView Physics::view(const ParticleState& s, const StageWork& w, const std::vector<double>& tx,
                        const std::vector<double>& ty) const {
  const std::vector<double>& p_flux = cfg_.gravity.enabled() ? w.p_flux : w.prim.p;
  return StageView{s, w.nbr, w.geo, w.prim, w.solids, tx, ty, p_flux, w.n_real, w.ghosts};
}

// Transport velocity: Lagrangian x_dot = u, except shifting and the wall-approach correction.
StageView Physics::transported_view(const ParticleState& s, StageWork& w) const {
  const StageView lagrangian = view(s, w, w.prim.u, w.prim.v);
  if (w.solids.empty() && !cfg_.transport.shifting()) return lagrangian;
  transport_velocity(lagrangian, cfg_.transport, w.xdot, w.ydot);
  return view(s, w, w.xdot, w.ydot);
}

namespace {

// The centres move with the transport velocity; every other rate starts at 0 (V: add_inviscid).
void start_rates(const StageView& v, Rates& r) {
  const int n = v.size();
  parallel_for(n, [&](int i) {
    r.x[i] = v.tx[i];
    r.y[i] = v.ty[i];
    r.m[i] = 0.0;
    r.px[i] = 0.0;
    r.py[i] = 0.0;
  });
}

// Back to the frame of each particle that crossed a line (Physics::with_ghosts): its rates of
// position and momentum across that line flip.
void unfold_rates(const StageWork& w, Rates& r) {
  for (std::size_t k = 0; k < w.folded.size(); ++k) {
    const int i = w.folded[k];
    if (w.folded_across[k] & across_x) {
      r.x[i] = -r.x[i];
      r.px[i] = -r.px[i];
    }
    if (w.folded_across[k] & across_y) {
      r.y[i] = -r.y[i];
      r.py[i] = -r.py[i];
    }
  }
}

}  // namespace

// The terms in a fixed order, each only if the scene enables it. With a symmetry line the rates
// are those of the extended cloud that prepare() built; the ghosts' entries are computed (they
// complete their real neighbours' sums) and then not used. What the interparticle terms add is
// internal, and so is cohesion: the torque removal takes both.
void Physics::rates(const ParticleState& real, StageWork& w, Rates& r, PhaseTimers& t) const {
  const ParticleState& s = cfg_.mirror.enabled ? w.ext : real;
  r.resize(s.size(), static_cast<int>(s.body.size()));
  const double t0 = now();
  const StageView v = transported_view(s, w);
  start_rates(v, r);
  if (cfg_.gravity.enabled()) add_gravity(v, cfg_.gravity, cfg_.eos, w.p_flux, r);
  begin_internal_forces(r, w.angular_momentum);
  add_inviscid(v, cfg_.ausm, w.inviscid, r);
  if (cfg_.viscous.enabled()) add_viscous(v, cfg_.viscous, w.viscous, r);
  end_internal_forces(r, w.angular_momentum);
  if (!w.solids.empty()) add_walls(v, cfg_.ausm, cfg_.viscous, w.walls, r);
  const double t1 = now();
  const SurfaceTensionWork* st = cfg_.surface_tension.enabled() ? &w.surface_tension : nullptr;
  if (st) add_surface_tension(v, cfg_.surface_tension, w.surface_tension, r);
  if (!s.body.empty()) body_rates(v, cfg_.gravity, st ? &st->contacts : nullptr, w.walls, r);
  const double t2 = now();
  remove_internal_torque(v, st, w.angular_momentum, r);
  unfold_rates(w, r);
  t.fluxes += (t1 - t0) + (now() - t2);
  t.surface_tension += t2 - t1;
}

// The smallest of the terms' limits, in a fixed order (ties go to the first). The limits that
// need no geometry take the smallest particle length sqrt(V_i); each is +inf when its term is off.
double Physics::stable_dt(const ParticleState& real, const StageWork& w, DtLimiter& limiter) const {
  const StageView v = view(cfg_.mirror.enabled ? w.ext : real, w, w.prim.u, w.prim.v);
  const double h_min = parallel_min(w.n_real, [&](int i) { return std::sqrt(w.geo.V[i]); });
  const double rho0 = cfg_.eos.rho0;
  const double candidates[] = {acoustic_dt(v, cfg_.cfl), dt_viscous(rho0, h_min, cfg_.viscous.mu),
                               dt_capillary(rho0, h_min, cfg_.surface_tension.sigma),
                               dt_gravity(h_min, cfg_.gravity.g.norm()),
                               dt_body(h_min, cfg_.cfl, max_body_speed(real.body))};
  const DtLimiter names[] = {DtLimiter::acoustic, DtLimiter::viscous, DtLimiter::capillary, DtLimiter::gravity,
                             DtLimiter::body};
  double dt = candidates[0];
  limiter = names[0];
  for (int k = 1; k < 5; ++k)
    if (candidates[k] < dt) { dt = candidates[k]; limiter = names[k]; }
  return dt;
}

}  // namespace fvpm
