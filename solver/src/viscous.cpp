// Viscous face stresses and wall shear; docs/method.md sections 6 and 4.1.
#include "fvpm/viscous.hpp"

namespace fvpm {

void GradientLSQ::add(const Vec2& r_ij, const Vec2& du) { add(r_ij, du, 1.0 / r_ij.squaredNorm()); }

void GradientLSQ::add(const Vec2& r_ij, const Vec2& du, double weight) {
    M += weight * (r_ij * r_ij.transpose());
    B += weight * (du * r_ij.transpose());
}

Mat2 GradientLSQ::solve() const {
    // M is symmetric positive semi-definite; det/tr^2 ~ lambda_min/lambda_max.
    const double det = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
    const double tr = M(0, 0) + M(1, 1);
    if (!(det > singular_tol * tr * tr)) return Mat2::Zero();  // also catches tr = 0 and NaN
    Mat2 Minv;
    Minv << M(1, 1), -M(0, 1), -M(1, 0), M(0, 0);
    Minv /= det;
    return B * Minv;
}

Vec2 viscous_face_traction(const Mat2& G_i, const Mat2& G_j, const Vec2& x_i, const Vec2& x_j,
                           const Vec2& u_i, const Vec2& u_j, const Vec2& beta_ij, double mu) {
    // Every step below maps onto itself or its exact negative under i <-> j: r, e, du flip sign,
    // Gbar is a commutative sum, so G_ij and tau are bitwise identical and tau.beta flips sign.
    const Vec2 r = x_j - x_i;
    const double d = r.norm();
    const Vec2 e = r / d;
    const Mat2 Gbar = 0.5 * (G_i + G_j);
    const Vec2 corr = (u_j - u_i) / d - Gbar * e;  // normal-derivative defect (docs/method.md 6)
    const Mat2 G = Gbar + corr * e.transpose();
    const Mat2 tau = mu * (G + G.transpose()) - ((2.0 / 3.0) * mu * G.trace()) * Mat2::Identity();
    return tau * beta_ij;
}

Vec2 wall_traction(const Vec2& u_i, const Vec2& u_wall, const Vec2& n_b, double distance,
                   double length_beta, double mu) {
    const Vec2 du = u_i - u_wall;
    const Vec2 du_t = du - du.dot(n_b) * n_b;  // tangential slip (docs/method.md 4.1)
    return (-mu * length_beta / distance) * du_t;
}

}  // namespace fvpm
