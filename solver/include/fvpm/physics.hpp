#pragma once
// Right-hand side of the semi-discrete FVPM system (docs/method.md 2.3) for one Runge-Kutta stage:
// neighbours -> exact geometry -> primitives -> the terms the scene enabled. A term that is not
// enabled is never called and allocates nothing. Each term is a module of its own, with its
// parameters, its pure pair, face or vertex functions, its time-step limit and its scratch:
//   pressure (AUSM+-up, always on)         flux.hpp
//   viscous stress (fluid.mu > 0)          viscous.hpp
//   surface tension (fluid.sigma > 0)      surface_tension.hpp: cohesion, adhesion at contact points
//   gravity (gravity.g != 0)               hydrostatic.hpp: about the hydrostatic state
//   solids (walls, discs)                  walls.hpp: wall pressure and no-slip shear, the discs'
//                                          motion under the reaction of all of these
//   transport velocity (solids, shifting)  shifting.hpp: shifting and the wall-approach correction
//   internal torque removal (always on)    angular_momentum.hpp
// This file holds what they share (StageWork), runs them in a fixed order (Physics::rates) and
// combines their time-step limits (Physics::stable_dt).
#include <string>
#include <vector>

#include "fvpm/angular_momentum.hpp"
#include "fvpm/errors.hpp"
#include "fvpm/flux.hpp"
#include "fvpm/geometry.hpp"
#include "fvpm/hydrostatic.hpp"
#include "fvpm/mirror.hpp"
#include "fvpm/particles.hpp"
#include "fvpm/shifting.hpp"
#include "fvpm/solids.hpp"
#include "fvpm/stage.hpp"
#include "fvpm/surface_tension.hpp"
#include "fvpm/viscous.hpp"
#include "fvpm/walls.hpp"

namespace fvpm {

// A stage's settings: what every term shares, then each term's own parameters (setup.cpp
// physics_config fills them from the scene).
struct PhysicsConfig {
  TaitEOS eos{1.0, 10.0, 7.0};  // [fluid]: the primitives, the hydrostatic state, rho0 of the limits
  double cfl = 0.4;             // [run]: the acoustic and body limits
  // Verlet skin of the neighbour list, as a fraction of the smallest support radius: the list is
  // rebuilt only when some particle has moved more than half the skin. Results do not depend on it.
  double skin_over_R = 0.2;
  // Symmetry lines (mirror.hpp): every stage runs on the particles plus the mirror images of
  // those near the lines; only the real particles' rates are used.
  SymmetryLines mirror;
  AusmParams ausm;                       // [ausm]: the pressure term, also at the solid faces
  ViscousParams viscous;                 // [fluid] mu
  SurfaceTensionParams surface_tension;  // [fluid] sigma
  GravityParams gravity;                 // [gravity]
  TransportParams transport;             // [transport]
};

// Wall-clock seconds spent per phase, summed over the run.
struct PhaseTimers {
  double neighbours = 0, geometry = 0, fluxes = 0, surface_tension = 0, integration = 0, output = 0;
};

// Everything a stage computes, kept between stages so a step allocates nothing once warm: first
// what several terms read (the StageView of Physics::rates is made of it), then each term's own
// scratch, which no other term writes.
struct StageWork {
  // Written by Physics::prepare.
  Solids solids;  // the solids at this stage: discs moved to the state's body positions
  // With symmetry lines: the real particles followed by their mirror ghosts (mirror.hpp), the
  // ghosts (fixed between neighbour-list builds), and the number of real particles. Every
  // per-particle array of the stage then has the extended size; index i < n_real is real particle i.
  ParticleState ext;
  MirrorGhosts ghosts;
  int n_real = 0;
  // Real particles that crossed a line this stage, and the lines each crossed (Physics::with_ghosts).
  std::vector<int> folded;
  std::vector<Reflection> folded_across;
  ParticleState fold;  // the stage state with those replaced by their mirror images
  NeighbourList nbr;
  std::vector<double> x_built, y_built;  // positions at the last neighbour-list build
  long neighbour_builds = 0;
  Geometry geo;
  Primitives prim;
  // Written in Physics::rates before the terms that read them.
  // The transport velocity (shifting.hpp transport_velocity, with solids or shifting only; = u
  // elsewhere): every term reads it as StageView::tx, ty.
  std::vector<double> xdot, ydot;
  // p - p_h, the pressure the fluxes see (add_gravity, gravity only): add_inviscid and add_walls
  // read it as StageView::p_flux.
  std::vector<double> p_flux;
  // Each term's scratch.
  InviscidWork inviscid;
  ViscousWork viscous;
  SurfaceTensionWork surface_tension;  // also the contact points of the last stage (probes read them)
  WallWork walls;                      // also the fluid force on each disc (the history reads it)
  AngularMomentumWork angular_momentum;  // also the first stage's regions (Integrator reads them)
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
  StageView view(const ParticleState& s, const StageWork& w, const std::vector<double>& tx,
                 const std::vector<double>& ty) const;
  StageView transported_view(const ParticleState& s, StageWork& w) const;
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
