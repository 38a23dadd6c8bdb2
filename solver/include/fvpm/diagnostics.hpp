#pragma once
// Scalar diagnostics of a prepared state (its stage-1 geometry and primitives), for history.csv,
// summary.json and the verification gates. Those of particular cases are probes (probe.hpp).
#include "fvpm/physics.hpp"

namespace fvpm {

struct Diagnostics {
  double mass = 0, KE = 0, max_speed = 0, Mach_max = 0;
  double area = 0, R_drop = 0;          // sum V_i; R = sqrt(sum V_i / pi), paper eq. (20)
  double p_mean = 0;                    // mean of the particle pressures
  int n_free_surface = 0;
  Vec2 centroid{0, 0}, momentum{0, 0};
  double angular_momentum = 0;          // about the centroid
  double K_star = 0;                    // mean |x_fs - centroid| / R over free-surface particles
  double D_moment = 0;                  // (Ixx - Iyy) / (Ixx + Iyy), mass-weighted about the centroid
  double V_drift = 0;                   // max_i |V_evolved - V_i| / V_i (docs/method.md 8.2)
  double min_wall_distance = 0;         // smallest centre distance from any solid [m]; 0 without solids
};

// With solids (the stage's: a dynamic body moves), min_wall_distance is measured.
Diagnostics diagnose(const ParticleState& s, const StageWork& w, const PhysicsConfig& cfg,
                     const Solids* solids = nullptr);

// Exposed-arc ends of particles i < n_real (not ghosts, mirror.hpp) that lie on solid b: its
// contact points with the free surface.
int solid_contacts(const Geometry& geo, int b, int n_real);

}  // namespace fvpm
