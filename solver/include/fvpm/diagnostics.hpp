#pragma once
// Scalar diagnostics of a prepared state (its stage-1 geometry and primitives), for history.csv,
// summary.json and the verification gates.
#include "fvpm/contact_angle.hpp"
#include "fvpm/physics.hpp"

namespace fvpm {

struct Diagnostics {
  double mass = 0, KE = 0, max_speed = 0, Mach_max = 0;
  double area = 0, R_drop = 0;          // sum V_i; R = sqrt(sum V_i / pi), paper eq. (20)
  double p_mean = 0, p_AN = 0, eps_p = 0, p_spread = 0;  // p_spread = max |p_i - p_mean| / p_AN
  int n_free_surface = 0;
  Vec2 centroid{0, 0}, momentum{0, 0};
  double angular_momentum = 0;          // about the centroid
  double K_star = 0;                    // mean |x_fs - centroid| / R over free-surface particles
  double D_moment = 0;                  // (Ixx - Iyy) / (Ixx + Iyy), mass-weighted about the centroid
  double V_drift = 0;                   // max_i |V_evolved - V_i| / V_i (docs/method.md 8.2)
  ContactAngle contact;                 // drop on a wall only (DiagnoseOptions::contact_wall)
  double min_wall_distance = 0;         // smallest centre distance from any solid [m]; 0 without solids
};

struct DiagnoseOptions {
  const Solids* solids = nullptr;  // the run's solids (for the contact angle and wall distance)
  int contact_wall = -1;           // >= 0: measure the contact angle against this wall
  double exclusion = 0;            // circle-fit points closer than this to the wall are left out [m]
};

Diagnostics diagnose(const ParticleState& s, const StageWork& w, const PhysicsConfig& cfg,
                     const DiagnoseOptions& opt = {});

}  // namespace fvpm
