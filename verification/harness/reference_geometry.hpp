#pragma once
// Independent reference computations for the top-hat FVPM geometry, written from the
// definitions in docs/method.md 3.1-3.6 and sharing no code with solver/src/geometry.cpp:
//   * exposed arcs by brute force: every crossing angle of a support circle with the other
//     circles and the solid surfaces, sorted; the midpoint of each gap is tested against every
//     other support and every solid (O(k^2) per circle);
//   * the fluid area |union of supports minus solids| as the boundary integral
//     1/2 closed-int (x dy - y dx) over the outline of the fluid domain (exposed arcs, and the
//     parts of wall lines and body circles inside the union, traversed with the fluid on the left);
//   * the same area by a row quadrature (midpoint rule in y, exact chord lengths in x);
//   * gamma_ij by direct 2-D quadrature (GSL) of int psi_i grad W_j / Sigma dx with a smoothed,
//     compactly supported kernel of width eps.
// Only fvpm::Solids (a plain description of walls and discs) and fvpm::Vec2 are shared.
#include <cstdint>
#include <vector>

#include "fvpm/solids.hpp"
#include "fvpm/vec2.hpp"

namespace fvpm::verify::ref {

// An exposed arc of circle i, CCW from ta to tb (radians), 0 <= ta < 2 pi, ta < tb <= ta + 2 pi.
struct Arc {
  int i;
  double ta, tb;
};

struct Exposure {
  std::vector<std::uint8_t> exposed;  // per particle: has an exposed arc
  std::vector<Vec2> E;                // per particle: sum over its exposed arcs of int n ds
  std::vector<double> length;         // per particle: total exposed arc length
  std::vector<Arc> arcs;              // by particle, then by start angle
};

// Crossing angles closer than merge_tol [rad] are merged (round-off at multiple points), so
// exposed arcs shorter than merge_tol are not resolved.
Exposure exposed_arcs(const std::vector<double>& x, const std::vector<double>& y,
                      const std::vector<double>& R, const Solids& solids, double merge_tol = 1e-10);

struct Area {
  double area = 0.0;            // |Omega| [m^2]
  double exposed_length = 0.0;  // length of the free surface (exposed arcs) [m]
  double solid_length = 0.0;    // length of wetted solid surface (walls, bodies) [m]
  double perimeter() const { return exposed_length + solid_length; }
};

// Boundary integral over the outline of Omega; `ex` must come from exposed_arcs on the same input.
Area fluid_area_boundary(const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<double>& R, const Solids& solids, const Exposure& ex,
                         double merge_tol = 1e-10);

// Row quadrature: rows y_k = y_anchor + (k + 1/2) h (k any integer) covering Omega; on each row
// the length of Omega is exact (union of chords minus solids); area = h * sum of lengths.
// This is cell-centre sampling with infinitely thin columns. Anchor rows at a horizontal wall so
// the jump of the row length there falls on a row boundary.
double fluid_area_rows(const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<double>& R, const Solids& solids, double h, double y_anchor);

// Smoothed top-hat: W = 1 for r <= R - eps, S((R - r)/eps) with S(t) = 3t^2 - 2t^3 (C1) for
// R - eps < r < R, exactly 0 for r >= R.
double smoothed_W(double r, double R, double eps);
double smoothed_dWdr(double r, double R, double eps);

struct GammaQuad {
  Vec2 gamma{0.0, 0.0};
  int status = 0;  // 0 if every GSL integration reported success
};

// gamma_ij = int_Omega W_i grad W_j / Sigma^2 dx (docs/method.md 2.2 with psi_i = W_i / Sigma), by nested
// GSL adaptive quadrature (gsl_integration_qag, 21-point Gauss-Kronrod) in polar coordinates
// around x_j over the band R_j - eps < r < R_j where grad W_j != 0, with break points at every
// crossing of the band circle with the other kernels' band edges and the solid surfaces.
GammaQuad gamma_smoothed(const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<double>& R, const Solids& solids, int i, int j, double eps,
                         double rel_tol = 1e-9);

}  // namespace fvpm::verify::ref
