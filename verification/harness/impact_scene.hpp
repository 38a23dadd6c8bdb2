#pragma once
// The cylinder-impact scene of the vella_impact case (verification/cases/vella_impact/vella_impact.toml, paper
// section IV.D) for one configuration; shared by the vella_impact and stability cases so that both
// run the same set-up. Units: l_c = 1 m, sqrt(l_c/g) = 1 s, rho = 1, sigma = 1.
#include "fvpm/scene.hpp"

namespace fvpm::verify {

// One impact configuration (dimensionless groups of docs/method.md 10.1).
struct Impact {
  double W = 0.36, F = 3.0;
  double R = 0.2;              // r / l_c
  double theta_deg = 100.0;    // contact angle on the cylinder
  double Re = 220.0;           // rho U_ref 2r / mu, U_ref = F_ref sqrt(g l_c)
  double F_ref = 3.2;          // the paper's boundary at W = 0.36
  int two_r_over_dx = 8;
  // Graded bath (scene drop.coarsen_*): 0 = uniform; else this many levels of 2x coarsening, level k
  // beyond coarsen_beyond_r 2^(k-1) r from the axis. It moves the paper's sinking run's depth by
  // <= 0.3% at 2-6x fewer particles (verification/cases/vella_impact/README.md "Graded bath").
  // Impacts only: the bath alone stays uniform, the one lattice that is exactly at rest.
  int coarsen_levels = 0;
  double coarsen_beyond_r = 3.0;
  double width = 4.0, depth = 2.5;  // bath [l_c]
  double t_end = 4.0;
  // > 0: this run.cfl instead of vella_impact.toml's (the regime study keeps the CFL of its stored
  // runs, whose brackets it confirms by rerunning their ends).
  double cfl = 0;
  int snapshots = 0;  // CSV snapshots over t_end (for the report's snapshot page)
  bool body = true;  // false: the bath alone, at rest, with c0 = 20 sqrt(g l_c) (the well-balance check)
  // > 0: the body is pushed down at this constant speed [sqrt(g l_c)] from above the surface instead
  // of falling (prescribed motion, no classifier, mu = impact_push_mu, c0 = 12): the quasi-static
  // force-depth curve whose maximum is the largest weight that can float (docs/method.md 10.5).
  double push_speed = 0;
  // A push's viscosity: false, impact_push_mu; true, the impacts' (from Re), for pushes compared
  // with an inviscid dynamic reference, which the push viscosity's drag would offset.
  bool push_at_impact_mu = false;
  // true: the body is placed at rest on the surface (F ignored) in a viscous liquid (mu =
  // impact_release_mu, c0 = 12), the static-floating test: viscosity changes no static
  // equilibrium, it only damps the approach, so the body comes to rest at an equilibrium or, with
  // none on its path, sinks (verification/cases/vella_impact/README.md "Static floating").
  bool static_release = false;
  // Model the half x > 0 only: a symmetry line through the cylinder's axis (scene [symmetry],
  // mirror ghost particles) and the half body. The whole bath's numbers to round-off (unit test
  // test_mirror.cpp) at half the particles.
  bool symmetry = true;
  // The side walls free-slip: they only bound the bath, and a no-slip boundary layer on them is
  // not part of the problem.
  bool free_slip_side_walls = true;
};

// Viscosity of the push runs: damps the meniscus ringing that the start of the push excites
// (capillary number mu U / sigma = 0.005 at U = 0.1; verification/cases/vella_impact/README.md
// "Static floating").
inline constexpr double impact_push_mu = 0.05;

// Viscosity of the static releases [sqrt(rho sigma l_c)]: the smallest round value whose approach
// keeps a 0.9 W_max body clear of the force maximum (measured, R = 0.2, theta = 100 deg: deepest
// centre 0.81 l_c at 0.5, 0.93 at 0.35, maximum at 0.95). At 1.0 the approach is critically damped
// but a 1.1 W_max body only creeps down (0.06 sqrt(g l_c) at t = 10, undecided).
inline constexpr double impact_release_mu = 0.5;

// The scene of one configuration: bath size and resolution, body density (from W), impact speed
// (from F), viscosity (from Re), sound speed 12 max(F, 3) and end time; validated.
Scene impact_scene(const Impact& c);

}  // namespace fvpm::verify
