#pragma once
// Contact angle of a drop resting on a planar wall, from particle data (docs/method.md 9.3).
//
// Primary measurement: a least-squares circle fitted to the free surface away from the wall (the
// 2D equilibrium shape without gravity is a circular cap). Points: the free-surface vertices and
// the mid-points of the exposed arcs, i.e. points of the boundary of the union of supports,
// excluding those within `exclusion` of the wall. With the fitted centre at height y_c above the
// wall and radius R_c (angle measured through the liquid):
//     cos theta = -y_c / R_c.
// Cross-checks from the cap geometry (2D, no gravity, docs/method.md 9.3):
//     height h (highest point of the union boundary above the wall) and base b (distance between
//     the outermost contact points P_f on the wall):  theta_hb   = 2 atan(2 h / b);
//     area A = sum V_i = R_c^2 (theta - sin theta cos theta)      ->  theta_area (R_c from the fit).
// And the paper's own reading (Fig. 3, noisy, O(dx) bias): theta_d, the mean over the contact
// points of the angle between n_t and the cohesive force sigma t_ij at the contact particle.
#include <vector>

#include "fvpm/geometry.hpp"
#include "fvpm/mirror.hpp"
#include "fvpm/solids.hpp"
#include "fvpm/surface_tension.hpp"

namespace fvpm {

struct CircleFit {
  Vec2 centre{0, 0};
  double radius = 0;
  double rms = 0;  // root-mean-square geometric residual |p - c| - r [m]
  int points = 0;
  bool ok = false;
};

// Least-squares circle through >= 3 points: the algebraic (Kasa) fit as the start, refined by
// Gauss-Newton on the geometric residuals |p_k - c| - r. Exact (to round-off) for points on a
// circle. ok = false for fewer than 3 points or collinear points.
CircleFit fit_circle(const std::vector<Vec2>& points);

// Solves A / R^2 = theta - sin(theta) cos(theta) for theta in [0, pi] (bisection; the right side
// increases monotonically from 0 to pi). NaN if A / R^2 is outside [0, pi].
double cap_angle_from_area(double area, double radius);

struct ContactAngle {
  bool ok = false;              // false: no contact points on the wall or too few fit points
  double theta = 0;             // circle fit [deg]
  double theta_hb = 0;          // 2 atan(2h/b) [deg]
  double theta_area = 0;        // from A = R_c^2 (theta - sin theta cos theta) [deg]
  double theta_d = 0;           // mean dynamic angle at the contact points (paper Fig. 3) [deg]
  double R_c = 0, y_c = 0;      // fitted radius; centre height above the wall [m]
  double t_c = 0;               // fitted centre's coordinate along the wall [m]
  double fit_rms = 0;           // [m]
  int fit_points = 0;
  double height = 0, base = 0;  // cap height h and base width b [m]
  double base_lo = 0, base_hi = 0;  // outermost contact points along the wall tangent T [m]
  double base_mid = 0;          // (base_lo + base_hi) / 2 [m]
  int contact_points = 0;
};

// Wall frame: origin wall.point, normal N = wall.normal (into the fluid), tangent T = (N_y, -N_x)
// (the +x axis for a floor with N = +y), as in setup.cpp. x, y, R: particle centres and radii;
// V: particle volumes (A = sum V); contacts: from the same stage's surface-tension pass (may be
// empty: theta_d is then 0). exclusion: fit points closer than this to the wall are left out [m].
// mirror: a vertical line the scene models one side of (mirror.hpp), the wall perpendicular to it;
// the measurement is of the whole drop: each fit point and contact point with its image, twice the
// area (theta_d, a mean over contact points, is the same over their images).
ContactAngle measure_contact_angle(const std::vector<double>& x, const std::vector<double>& y,
                                   const std::vector<double>& R, const std::vector<double>& V,
                                   const Geometry& g, const Solids& solids, int wall,
                                   const std::vector<ContactPoint>& contacts, double exclusion,
                                   const SymmetryLines& mirror = {});

}  // namespace fvpm
