// Tait EOS, paper eq. (4); docs/method.md section 2.1.
#include "fvpm/eos.hpp"

#include <cmath>

namespace fvpm {

double TaitEOS::stiffness() const { return rho0 * c0 * c0 / gamma; }

double TaitEOS::pressure(double rho) const {
    return stiffness() * (std::pow(rho / rho0, gamma) - 1.0);
}

double TaitEOS::sound_speed(double rho) const {
    // c^2 = dp/drho = c0^2 (rho/rho0)^(gamma-1)
    return c0 * std::pow(rho / rho0, 0.5 * (gamma - 1.0));
}

double TaitEOS::density(double p) const {
    return rho0 * std::pow(1.0 + p / stiffness(), 1.0 / gamma);
}

}  // namespace fvpm
