#pragma once
// Tait (weakly-compressible) equation of state, paper eq. (4) / docs/method.md section 2.1:
//   p(rho) = (rho0 c0^2 / gamma) [ (rho/rho0)^gamma - 1 ],   c(rho) = c0 (rho/rho0)^((gamma-1)/2)
// Zero ambient pressure: p(rho0) = 0 exactly. p may be negative (tension), down to -rho0 c0^2/gamma.
// SI units: rho [kg/m^3], c [m/s], p [Pa]. Pure functions; no allocation, no I/O.

namespace fvpm {

struct TaitEOS {
    double rho0;         // reference density [kg/m^3]
    double c0;           // reference sound speed [m/s]
    double gamma = 7.0;  // Tait exponent [-]

    // Tait stiffness B = rho0 c0^2 / gamma [Pa].
    double stiffness() const;
    // p(rho) [Pa], paper eq. (4). Precondition rho > 0.
    double pressure(double rho) const;
    // c(rho) = sqrt(dp/drho) [m/s]. Precondition rho > 0.
    double sound_speed(double rho) const;
    // Inverse of pressure(): rho(p) = rho0 (1 + p/B)^(1/gamma) [kg/m^3].
    // Precondition p > -B (otherwise the result is NaN: no density has that pressure).
    double density(double p) const;
};

}  // namespace fvpm
