#pragma once
// Viscous stresses at interparticle faces and walls (docs/method.md sections 6 and 4.1).
// Convention: (grad u)_ab = du_a/dx_b. Newtonian stress, paper eq. (1)-(4) / docs/method.md 2.1:
//   tau = mu (G + G^T) - (2/3) mu tr(G) I.
// The gradient and stress functions are pure: no allocation, no I/O, no threads. The stage's
// viscous term built on them, add_viscous, and its time-step limit follow at the end.
#include <vector>

#include "fvpm/stage.hpp"
#include "fvpm/vec2.hpp"

namespace fvpm {

// Weighted least-squares velocity gradient of one particle i (docs/method.md section 6):
//   G_i = B M^{-1},  B = sum_j w_ij du_ij (x) r_ij,  M = sum_j w_ij r_ij (x) r_ij,
//   r_ij = x_j - x_i, du_ij = u_j - u_i, default w_ij = 1/|r_ij|^2.
// Exact for linear velocity fields (du = A r  =>  B = A M  =>  G = A).
// Wall foot points (x_w, u_b) are added like neighbours (no-slip ghost point, docs/method.md 6).
struct GradientLSQ {
    Mat2 M = Mat2::Zero();
    Mat2 B = Mat2::Zero();

    // Relative threshold on det(M)/tr(M)^2 (~ lambda_min/lambda_max) below which M is singular.
    static constexpr double singular_tol = 1e-10;

    // Add one stencil point with weight 1/|r_ij|^2. Precondition r_ij != 0.
    void add(const Vec2& r_ij, const Vec2& du);
    // Add one stencil point with an explicit weight [any units; only ratios matter].
    void add(const Vec2& r_ij, const Vec2& du, double weight);
    // G = B M^{-1} [1/s]. Returns the zero matrix if M is singular (all r_ij collinear, or fewer than
    // 2 points): the gradient along the missing direction is then undetermined, and a partial
    // (pseudo-inverse) gradient would bias the face stress; with G = 0 the compact normal-derivative
    // correction of viscous_face_traction still supplies (u_j - u_i)/|r| across every face.
    Mat2 solve() const;
};

// Viscous traction tau_ij . beta_ij [N/m per unit depth] on particle i from face (i, j), with the
// compact normal-derivative correction (docs/method.md 6):
//   Gbar = (G_i + G_j)/2,  e = r/|r|,  r = x_j - x_i,
//   G_ij = Gbar + [ (u_j - u_i)/|r| - Gbar e ] (x) e,
//   tau  = mu (G_ij + G_ij^T) - (2/3) mu tr(G_ij) I.
// Use: d(m u)_i/dt += viscous_face_traction(...) (beta_ij points from i towards j).
// EXACTLY antisymmetric: swapping i <-> j and beta -> -beta gives the bitwise negative.
// Precondition x_i != x_j.
Vec2 viscous_face_traction(const Mat2& G_i, const Mat2& G_j, const Vec2& x_i, const Vec2& x_j,
                           const Vec2& u_i, const Vec2& u_j, const Vec2& beta_ij, double mu);

// No-slip wall shear force [N/m per unit depth] on particle i (docs/method.md 4.1):
//   F = tau_b . beta_ib = -mu (u_i - u_wall)_tangential / delta * |beta_ib|,
// tangential = component orthogonal to the unit wall normal n_b. Opposes the particle's slip
// relative to the wall. distance = delta_i (x_i to wall), already floored by the caller
// (docs/method.md 4.1: 0.25 dx); length_beta = |beta_ib| [m]. Free-slip walls: do not call.
Vec2 wall_traction(const Vec2& u_i, const Vec2& u_wall, const Vec2& n_b, double distance,
                   double length_beta, double mu);

// The viscous term's parameters (scene [fluid] mu, and the lattice spacing).
struct ViscousParams {
  double mu = 0.0;  // dynamic viscosity [Pa s]; 0 disables the term
  // Floor of the wall distance delta_i in the no-slip shear stress mu u_t / delta_i and in the
  // gradient's wall points [m] (docs/method.md 4.1: 0.25 dx; setup.cpp). 0: 0.25 R_i.
  double wall_delta_min = 0.0;
  bool enabled() const { return mu > 0.0; }
};

// Scratch of add_viscous: the least-squares velocity gradient of every particle.
struct ViscousWork {
  std::vector<Mat2> grad;
};

// Viscous stress at the interparticle faces into the momentum rates (docs/method.md 6); the wall
// shear is the solids' term (walls.hpp add_walls).
void add_viscous(const StageView& v, const ViscousParams& prm, ViscousWork& work, Rates& r);

// Viscous diffusion: dt <= C_v rho dx^2 / mu  (docs/method.md 8.3) [s]. +inf if mu <= 0.
double dt_viscous(double rho, double dx, double mu, double C_v = 0.125);

}  // namespace fvpm
