#pragma once
// Time-step limits that need no geometry (docs/method.md 8.3). Each returns +infinity when its
// physics is switched off. The acoustic limit needs beta_ij and V_i: the caller computes it.
// SI units: rho [kg/m^3], dx [m], mu [Pa s], sigma [N/m], g [m/s^2]; results in [s].

namespace fvpm {

// Viscous diffusion: dt <= C_v rho dx^2 / mu  (docs/method.md 8.3). +inf if mu <= 0.
double dt_viscous(double rho, double dx, double mu, double C_v = 0.125);

// Capillary wave: dt <= sqrt(rho dx^3 / (2 pi sigma))  (Brackbill, Kothe & Zemach 1992). +inf if sigma <= 0.
double dt_capillary(double rho, double dx, double sigma);

// Body force: dt <= 0.25 sqrt(dx / |g|)  (docs/method.md 8.3). +inf if g == 0.
double dt_gravity(double dx, double g);

// A moving solid crosses at most cfl * dx per step: dt <= cfl dx / |V_body|. The fluid's response
// is in the acoustic limit; this one keeps a body faster than the fluid can follow from passing
// through it between two geometry updates. +inf if no body moves.
double dt_body(double dx, double cfl, double body_speed);

}  // namespace fvpm
