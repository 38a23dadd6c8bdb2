#pragma once
// Hydrostatic reference state of a Tait liquid under uniform gravity, for the well-balanced
// gravity treatment (docs/method.md 7; the bath at rest is gated in the vella_impact case,
// verification/cases/vella_impact/README.md).
//
// The momentum equation is written about the hydrostatic state (p_h, rho_h):
//     -grad p + rho g = -grad(p - p_h) + (rho - rho_h) g,      grad p_h = rho_h g,
// so the fluxes see only p' = p - p_h and the body force only (m_i - rho_h(x_i) V_i) g. A bath at
// rest with rho_i = rho_h(x_i) then has p' = 0 and no source: it is in discrete equilibrium
// exactly, whatever the particle arrangement (the plain scheme is not: sum_j p_ij beta_ij is only
// approximately V_i grad p for a disordered cloud, and AUSM's pressure diffusion turns the
// hydrostatic pressure difference of two particles at rest into a mass flux). The replaced terms
// have the same continuum limit: sum_j p_h beta_ij + solid and exposed-arc terms -> V_i grad p_h.
// The p_h part of the free-surface term does not cancel and is kept (add_gravity).
//
// Exact Tait hydrostatics, z = depth below the datum along g, B = rho0 c0^2 / gamma:
//     dp/dz = rho(p) |g|,  rho = rho0 (1 + p/B)^(1/gamma)
//  => (1 + p/B)^((gamma-1)/gamma) = 1 + ((gamma-1)/gamma) rho0 |g| z / B     (gamma > 1)
//     1 + p/B = exp(rho0 |g| z / B)                                           (gamma = 1)
#include <vector>

#include "fvpm/eos.hpp"
#include "fvpm/geometry.hpp"
#include "fvpm/stage.hpp"
#include "fvpm/vec2.hpp"

namespace fvpm {

class Hydrostatic {
 public:
  Hydrostatic() = default;
  // datum: the level where p_h = 0, as the value of g_hat . x there (g_hat = g / |g|).
  Hydrostatic(const TaitEOS& eos, const Vec2& g, double datum);
  bool enabled() const { return g_norm_ > 0.0; }
  double depth(const Vec2& x) const { return g_hat_.dot(x) - datum_; }
  double pressure(const Vec2& x) const;  // p_h [Pa]
  double density(const Vec2& x) const;   // rho_h [kg/m^3]
  const Vec2& g() const { return g_; }
  double datum() const { return datum_; }
  // int p_h n ds over the arc of the circle (centre xc, radius R) from angle a to b > a [rad],
  // n the outward normal, with p_h linearised about xc (its curvature is O(rho g^2 R^2 / c^2)).
  Vec2 arc_force(const Vec2& xc, double R, double a, double b) const;

 private:
  TaitEOS eos_{1.0, 1.0, 7.0};
  Vec2 g_{0.0, 0.0}, g_hat_{0.0, 0.0};
  double g_norm_ = 0.0, datum_ = 0.0;
};

// The datum for which the hydrostatic pressure on the exposed arcs has no net component along g:
// for a flat lattice every surface particle is then in equilibrium with p' = 0, so the bath
// starts in the discrete equilibrium exactly (with a datum at the top centres + dx/2, the top
// layer feels sum int p_h n ds != 0 and the bath starts with a transient of ~1e-3 sqrt(g l)).
// For R = dx the datum is ~0.96 R above the top centres. Secant iterations on the exact Tait
// pressure. Without exposed arcs: the highest centre.
double balanced_datum(const TaitEOS& eos, const Vec2& g, const std::vector<double>& x,
                      const std::vector<double>& y, const std::vector<double>& R,
                      const std::vector<ExposedArc>& arcs);

// The gravity term's parameters (scene [gravity]).
struct GravityParams {
  Vec2 g{0.0, 0.0};  // [m/s^2]; 0 disables the term
  // The reference state it runs about: set with g (simulation.cpp, from the initial particles;
  // else Physics sets a datum at 0).
  Hydrostatic hydro;
  bool enabled() const { return g.x() != 0.0 || g.y() != 0.0; }
};

// Gravity about the hydrostatic state: p_flux = p - p_h, the pressure the fluxes see; the body
// force (m_i - rho_h(x_i) V_i) g and the hydrostatic pressure on the exposed arcs into the
// momentum rates. eos: the fluid's.
void add_gravity(const StageView& v, const GravityParams& prm, const TaitEOS& eos, std::vector<double>& p_flux,
                 Rates& r);

// Body force: dt <= 0.25 sqrt(dx / |g|)  (docs/method.md 8.3) [s]. +inf if g == 0.
double dt_gravity(double dx, double g);

}  // namespace fvpm
