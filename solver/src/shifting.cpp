#include "fvpm/shifting.hpp"

#include <cmath>
#include <numbers>

#include "fvpm/parallel.hpp"
#include "fvpm/walls.hpp"

namespace fvpm {

double wendland_c2_dwdr(double r, double support) {
  const double h = 0.5 * support;
  const double q = r / h;
  if (!(q < 2.0)) return 0.0;
  const double alpha = 7.0 / (4.0 * std::numbers::pi * h * h);
  const double a = 1.0 - 0.5 * q;
  return -alpha / h * 5.0 * q * a * a * a;
}

namespace {

// V_j grad_i W(|x_i - x_j|) for a source point x_j of volume V_j.
Vec2 kernel_gradient(const Vec2& xi, const Vec2& xj, double Vj, double support) {
  const Vec2 d = xi - xj;
  const double r = d.norm();
  if (!(r > 0.0)) return Vec2(0, 0);
  return (Vj * wendland_c2_dwdr(r, support) / r) * d;
}

// Mirror image of x across solid b's tangent line at its foot point.
Vec2 mirror(const Solids& solids, int b, const Vec2& x) {
  const Vec2 foot = solid_foot(solids, b, x);
  return 2.0 * foot - x;
}

// Concentration gradient sum_j V_j grad_i W at particle i, mirror images of solids included.
Vec2 concentration_gradient(const ShiftInputs& in, int i) {
  const Vec2 xi(in.x[i], in.y[i]);
  Vec2 g(0, 0);
  for (int q = in.nbr.offset[i]; q < in.nbr.offset[i + 1]; ++q) {
    const int j = in.nbr.index[q];
    g += kernel_gradient(xi, Vec2(in.x[j], in.y[j]), in.geo.V[j], in.R[i] + in.R[j]);
  }
  for (int b = 0; b < in.solids.count(); ++b) {
    if (!(fluid_distance(in.solids, b, xi) < 2.0 * in.R[i])) continue;
    g += kernel_gradient(xi, mirror(in.solids, b, xi), in.geo.V[i], 2.0 * in.R[i]);
    for (int q = in.nbr.offset[i]; q < in.nbr.offset[i + 1]; ++q) {
      const int j = in.nbr.index[q];
      const Vec2 xj(in.x[j], in.y[j]);
      if (!(fluid_distance(in.solids, b, xj) < in.R[i] + in.R[j])) continue;
      g += kernel_gradient(xi, mirror(in.solids, b, xj), in.geo.V[j], in.R[i] + in.R[j]);
    }
  }
  return g;
}

// The direction the shift of i may not have: its own exposed normal, or that of the free-surface
// neighbours it borders; zero in the interior.
Vec2 surface_normal(const ShiftInputs& in, int i) {
  if (in.geo.free_surface[i]) return in.geo.E[i];
  Vec2 n(0, 0);
  for (int q = in.nbr.offset[i]; q < in.nbr.offset[i + 1]; ++q) {
    const int j = in.nbr.index[q];
    if (in.geo.free_surface[j]) n += in.geo.E[j];
  }
  return n;
}

// Inside the wall layer (half a support radius: the first lattice row) shifting never moves a
// centre toward a solid; the free-surface projection can turn a contact particle's shift into the
// wall. Farther out it may: that is how the row next to the wall is refilled under a spreading drop.
Vec2 without_solid_approach(const ShiftInputs& in, int i, Vec2 du) {
  const Vec2 xi(in.x[i], in.y[i]);
  for (int b = 0; b < in.solids.count(); ++b) {
    if (!(fluid_distance(in.solids, b, xi) < 0.5 * in.R[i])) continue;
    const Vec2 N = solid_normal_at(in.solids, b, solid_foot(in.solids, b, xi));
    const double dn = du.dot(N);
    if (dn < 0.0) du -= dn * N;
  }
  return du;
}

}  // namespace

void add_shifting_velocity(const ShiftInputs& in, double U_s, std::vector<double>& ux, std::vector<double>& uy) {
  const int n = static_cast<int>(in.x.size());
  parallel_for(n, [&](int i) {
    Vec2 du = (-U_s * in.R[i]) * concentration_gradient(in, i);
    const Vec2 nrm = surface_normal(in, i);
    const double nn = nrm.dot(nrm);
    if (nn > 0.0) du -= (du.dot(nrm) / nn) * nrm;
    if (!in.solids.empty()) du = without_solid_approach(in, i, du);
    ux[i] += du.x();
    uy[i] += du.y();
  });
}

}  // namespace fvpm
