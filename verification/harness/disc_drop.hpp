#pragma once
// A drop resting on a fixed disc without gravity: the contact_angle case's check of the adhesion
// model on a curved wall, which the vella_impact case's floating cylinder relies on.
//
// At equilibrium the free surface is a circular arc that meets the disc at theta_e through the
// liquid. The angle is measured like the flat-wall one (docs/method.md 9.3), by a least-squares circle
// through the free-surface vertices and exposed-arc mid-points, leaving out those near the disc.
// The contact angle of two circles then follows from their radii and the distance of their
// centres, with no local slope to estimate. A direct angle on the impact's small cylinder is
// ill-conditioned: its radius is 4 particle spacings, so the disc's tangent turns by 14 deg from one
// spacing to the next (verification/cases/contact_angle/README.md, "On a disc").
#include <filesystem>

#include "fvpm/particles.hpp"
#include "fvpm/solids.hpp"

namespace fvpm::verify {

// The angle through the liquid at which a circular interface (centre c_i, radius rho; liquid
// inside it) meets a disc (centre c_d, radius r; liquid outside it):
//   cos theta = (r^2 + rho^2 - |c_i - c_d|^2) / (2 r rho)   [deg; NaN if the circles do not cross]
// (the outward normals of the disc and of the liquid at a crossing point make the angle theta; the
// flat wall's cos theta = -y_c / R_c is the limit r -> infinity).
double circle_contact_angle(const Vec2& c_d, double r, const Vec2& c_i, double rho);

// The initial cloud: a square drop of side L (L_over_dx lattice spacings, support radius = dx)
// centred on x = 0 on top of the disc, its lattice continued down to the disc (centres at least
// dx / 2 from its surface), at rest with uniform density rho0 (mass = rho0 x the geometric
// volume). Written as a CSV with the columns `initial.from` reads (x, y, u, v, m, R).
void write_disc_drop_cloud(const std::filesystem::path& path, const Disc& disc, double L, int L_over_dx, double rho0);

struct DiscDropAngle {
  bool ok = false;  // the fit had >= 3 points and its circle crosses the disc
  double theta = 0;  // [deg]
  double R_c = 0;    // fitted radius [m]
  Vec2 centre{0, 0};
  double fit_rms = 0;  // [m]
  int fit_points = 0;
};

// The contact angle of the drop s on `disc`: fit points closer than `exclusion` to the disc's
// surface are left out.
DiscDropAngle measure_disc_drop_angle(const ParticleState& s, const Disc& disc, double exclusion);

}  // namespace fvpm::verify
