// Time-step limits, docs/method.md section 8.3.
#include "fvpm/timestep.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace fvpm {

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
}

double dt_viscous(double rho, double dx, double mu, double C_v) {
    if (!(mu > 0.0)) return inf;
    return C_v * rho * dx * dx / mu;
}

double dt_capillary(double rho, double dx, double sigma) {
    if (!(sigma > 0.0)) return inf;
    return std::sqrt(rho * dx * dx * dx / (2.0 * std::numbers::pi * sigma));
}

double dt_gravity(double dx, double g) {
    const double ga = std::abs(g);
    if (ga == 0.0) return inf;
    return 0.25 * std::sqrt(dx / ga);
}

double dt_body(double dx, double cfl, double body_speed) {
    if (!(body_speed > 0.0)) return inf;
    return cfl * dx / body_speed;
}

}  // namespace fvpm
