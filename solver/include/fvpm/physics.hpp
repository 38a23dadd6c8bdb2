#pragma once
// Right-hand side of the semi-discrete FVPM system (docs/method.md 2.3) for one Runge-Kutta stage:
// neighbours -> exact geometry -> primitives -> the terms the scene enabled. A term that is not
// enabled is never called and allocates nothing.
// Solids (walls, discs) add, only when present: the wall pressure and no-slip shear
// (walls.hpp, docs/method.md 4.1), the foot point in the velocity gradient, the wall term of the
// volume equation, adhesion at contact points (surface_tension.hpp, eq. 17), the wall-approach
// transport correction (walls.hpp) and a check that no centre has reached a solid. Discs move
// with ParticleState::body; one with mass gets the reaction of all of these (body_rates).
// Gravity runs about the hydrostatic state (hydrostatic.hpp, add_gravity). Particle shifting
// (shifting.hpp), only when the scene asks for it, adds to the transport velocity.
#include <string>
#include <vector>

#include "fvpm/errors.hpp"
#include "fvpm/angular_momentum.hpp"
#include "fvpm/flux.hpp"
#include "fvpm/geometry.hpp"
#include "fvpm/hydrostatic.hpp"
#include "fvpm/mirror.hpp"
#include "fvpm/particles.hpp"
#include "fvpm/solids.hpp"
#include "fvpm/surface_tension.hpp"

namespace fvpm {

struct PhysicsConfig {
  TaitEOS eos{1.0, 10.0, 7.0};
  AusmParams ausm;
  double mu = 0.0;     // dynamic viscosity [Pa s]; 0 disables the viscous term
  double sigma = 0.0;  // surface tension [N/m]; 0 disables cohesion
  Vec2 g{0.0, 0.0};    // gravity [m/s^2]; 0 disables it
  // Hydrostatic reference of the well-balanced gravity terms (hydrostatic.hpp); set with g.
  Hydrostatic hydro;
  double cfl = 0.4;
  // Floor of the wall distance delta_i in the no-slip shear stress mu u_t / delta_i [m]
  // (docs/method.md 4.1: 0.25 dx; physics_config() sets it from the scene). 0: 0.25 R_i.
  double wall_delta_min = 0.0;
  // Wall layer of the transport correction (walls.hpp wall_approach_correction) [m]
  // (physics_config(): 0.5 dx, the initial lattice distance). 0: 0.5 R_i.
  double wall_layer = 0.0;
  // Floor of that correction (walls.hpp; physics_config(): 0.25 dx with shifting, else 0) [m].
  double wall_floor = 0.0;
  // Verlet skin of the neighbour list, as a fraction of the smallest support radius: the list is
  // rebuilt only when some particle has moved more than half the skin. Results do not depend on it.
  double skin_over_R = 0.2;
  // Speed scale of particle shifting (shifting.hpp) [m/s]; 0 = Lagrangian transport, not computed.
  double shift_speed = 0.0;
  // Symmetry line x = mirror_x (mirror.hpp): every stage runs on the particles plus the mirror
  // images of those near the line; only the real particles' rates are used.
  SymmetryLine mirror;
  bool viscous() const { return mu > 0.0; }
  bool cohesion() const { return sigma > 0.0; }
  bool gravity() const { return g.x() != 0.0 || g.y() != 0.0; }
  bool shifting() const { return shift_speed > 0.0; }
};

// Wall-clock seconds spent per phase, summed over the run.
struct PhaseTimers {
  double neighbours = 0, geometry = 0, fluxes = 0, surface_tension = 0, integration = 0, output = 0;
};

// Everything a stage computes, kept between stages so a step allocates nothing once warm.
struct StageWork {
  Solids solids;  // the solids at this stage: discs moved to the state's body positions
  // With a symmetry line: the real particles followed by their mirror ghosts (mirror.hpp), the
  // ghosts' sources (fixed between neighbour-list builds), and the number of real particles. Every
  // per-particle array below then has the extended size; index i < n_real is real particle i.
  ParticleState ext;
  std::vector<int> ghost_src;
  int n_real = 0;
  std::vector<int> folded;  // real particles that crossed the line this stage (Physics::with_ghosts)
  ParticleState fold;       // the stage state with those replaced by their mirror images
  NeighbourList nbr;
  std::vector<double> x_built, y_built;  // positions at the last neighbour-list build
  long neighbour_builds = 0;
  Geometry geo;
  Primitives prim;
  std::vector<Mat2> grad;       // velocity gradients (viscous only)
  std::vector<double> xdot, ydot;  // transport velocity (solids or shifting only; = u elsewhere)
  std::vector<double> fst_x, fst_y;  // surface-tension forces
  std::vector<double> p_flux;        // p - p_h: the pressure the fluxes see (gravity only)
  // A |beta_ij| times the AUSM+-up flux (mass, momentum x, y) of each pair, computed once, in the
  // slot of the lower index; the other particle reads it negated (the flux is exactly antisymmetric).
  struct PairFlux { double m = 0, px = 0, py = 0; };
  std::vector<PairFlux> pair_flux;
  std::vector<Vec2> face_force;      // force on the particle through each solid face [N/m]
  std::vector<Vec2> body_force;      // fluid force on each disc [N/m] (dynamic discs only)
  SurfaceTensionWork st;             // vertex list scratch; contact points of the last stage
  // The internal torque's removal (angular_momentum.hpp): the stage's connected regions, the
  // momentum rates of the internal terms, the transport velocity's torque per particle.
  Regions regions;
  RegionMoments region_moments;
  std::vector<double> f_int_x, f_int_y, tau_transport;
};

// Time derivatives of the conserved state.
struct Rates {
  std::vector<double> x, y, m, px, py, V;
  std::vector<double> body;  // d/dt of ParticleState::body
  void resize(int n, int n_body) {
    x.resize(n); y.resize(n); m.resize(n); px.resize(n); py.resize(n); V.resize(n); body.assign(n_body, 0.0);
  }
};

enum class DtLimiter { acoustic, viscous, capillary, gravity, end_time, body };  // stored by value in checkpoints
const char* to_string(DtLimiter l);

class Physics {
 public:
  Physics(PhysicsConfig cfg, Solids solids);
  const PhysicsConfig& config() const { return cfg_; }
  const Solids& solids() const { return solids_; }
  // Geometry and primitives of state s into w (the part of a stage every term reads).
  void prepare(const ParticleState& s, StageWork& w, PhaseTimers& t) const;
  // Rates of state s from the prepared w.
  void rates(const ParticleState& s, StageWork& w, Rates& r, PhaseTimers& t) const;
  // Stable time step for the prepared state, and which limit set it.
  double stable_dt(const ParticleState& s, const StageWork& w, DtLimiter& limiter) const;

 private:
  void pair_fluxes(const ParticleState& s, StageWork& w, const std::vector<double>& tx, const std::vector<double>& ty) const;
  void add_inviscid(const ParticleState& s, StageWork& w, const std::vector<double>& tx,
                    const std::vector<double>& ty, Rates& r) const;
  void transport_velocity(const ParticleState& s, StageWork& w) const;
  void add_viscous(const ParticleState& s, StageWork& w, Rates& r) const;
  void add_surface_tension(const ParticleState& s, StageWork& w, Rates& r) const;
  void add_walls(const ParticleState& s, StageWork& w, const std::vector<double>& tx,
                 const std::vector<double>& ty, Rates& r) const;
  void add_gravity(const ParticleState& s, StageWork& w, Rates& r) const;
  void body_rates(StageWork& w, Rates& r) const;
  void remove_internal_torque(const ParticleState& s, StageWork& w, const std::vector<double>& tx,
                              const std::vector<double>& ty, Rates& r) const;
  void stage_solids(const ParticleState& s, StageWork& w) const;
  void check_centres(const ParticleState& s, const Solids& solids) const;
  void update_neighbours(const ParticleState& s, StageWork& w) const;
  const ParticleState& with_ghosts(const ParticleState& s, StageWork& w) const;
  PhysicsConfig cfg_;
  Solids solids_;
};

// Initial body entries of ParticleState::body for these solids (centres and velocities).
std::vector<double> initial_body_state(const Solids& solids);

// A particle centre reached a solid (Physics::prepare checks before the geometry, which cannot
// represent it). The run loop turns it into an InstabilityError with the step and time.
struct SolidCrossingError : std::runtime_error {
  SolidCrossingError(int particle, int solid, Vec2 x, double distance);
  int particle, solid;
  Vec2 x;           // the centre [m]
  double distance;  // signed distance from the solid surface, <= 0 [m]
};

}  // namespace fvpm
