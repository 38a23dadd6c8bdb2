// AUSM+-up for a moving interface, barotropic; docs/method.md section 5, Liou (2006) JCP 214.
// Evaluation order is chosen so that (L,R,n,w) -> (R,L,-n,-w) maps every operation onto its own
// negation or onto itself: the flux is then exactly antisymmetric (see flux.hpp).
#include "fvpm/flux.hpp"

#include <algorithm>
#include <cmath>

namespace fvpm {

namespace {
// Liou 2006 eq. 19: M2+-(M) = +-1/4 (M +- 1)^2
inline double m2_plus(double M) { return 0.25 * (M + 1.0) * (M + 1.0); }
inline double m2_minus(double M) { return -0.25 * (M - 1.0) * (M - 1.0); }
}  // namespace

// Liou 2006 eqs. 18, 20: M4+(M) = M1+(M) if |M| >= 1 else M2+(M) [1 - 16 beta M2-(M)]
double ausm_m4_plus(double M, double beta) {
    if (std::abs(M) >= 1.0) return 0.5 * (M + std::abs(M));
    return m2_plus(M) * (1.0 - 16.0 * beta * m2_minus(M));
}

double ausm_m4_minus(double M, double beta) { return -ausm_m4_plus(-M, beta); }

// Liou 2006 eqs. 21-22: P5+(M) = M1+(M)/M if |M| >= 1 else M2+(M) [(2 - M) - 16 alpha M M2-(M)]
double ausm_p5_plus(double M, double alpha) {
    if (std::abs(M) >= 1.0) return M > 0.0 ? 1.0 : 0.0;  // M1+(M)/M, exactly
    return m2_plus(M) * ((2.0 - M) - 16.0 * alpha * M * m2_minus(M));
}

double ausm_p5_minus(double M, double alpha) { return ausm_p5_plus(-M, alpha); }

AusmInterface ausm_plus_up_interface(const FaceState& L, const FaceState& R, const Vec2& n, double w,
                                     const AusmParams& prm) {
    // Relative normal velocities in the frame of the moving interface (docs/method.md 5.1).
    const double qL = L.u.dot(n) - w;
    const double qR = R.u.dot(n) - w;
    const double a = 0.5 * (L.c + R.c);  // a_1/2 (docs/method.md 5.2)
    const double ML = qL / a;
    const double MR = qR / a;

    const double Mbar2 = (qL * qL + qR * qR) / (2.0 * a * a);                                 // eq. 70
    const double Mo2 = std::min(1.0, std::max(Mbar2, prm.M_inf * prm.M_inf));                 // eq. 71
    const double Mo = std::sqrt(Mo2);
    const double fa = Mo * (2.0 - Mo);                                                        // eq. 72
    const double alpha = (3.0 / 16.0) * (-4.0 + 5.0 * fa * fa);                               // eq. 76
    const double beta = 1.0 / 8.0;

    const double rho_half = 0.5 * (L.rho + R.rho);
    const double Mp = -(prm.K_p / fa) * std::max(1.0 - prm.sigma_p * Mbar2, 0.0) * (R.p - L.p) /
                      (rho_half * a * a);                                                     // eq. 73
    // Parenthesised so the L<->R swap maps (A + B) onto (-B - A) = -(A + B) exactly.
    const double M_half = (ausm_m4_plus(ML, beta) + ausm_m4_minus(MR, beta)) + Mp;
    const double mdot = a * M_half * (M_half > 0.0 ? L.rho : R.rho);                          // eq. 74

    const double P5pL = ausm_p5_plus(ML, alpha);
    const double P5mR = ausm_p5_minus(MR, alpha);
    const double P5P5 = P5pL * P5mR;                 // one product: symmetric under the swap
    const double dun = (R.u - L.u).dot(n);           // = qR - qL, frame independent (docs/method.md 5.4)
    const double p_u = -prm.K_u * P5P5 * (L.rho + R.rho) * (fa * a) * dun;                    // eq. 75
    const double p_half = (P5pL * L.p + P5mR * R.p) + p_u;                                    // eq. 75

    return AusmInterface{mdot, p_half, M_half, a};
}

InterfaceFlux ausm_plus_up_flux(const FaceState& L, const FaceState& R, const Vec2& n, double w,
                                const AusmParams& prm) {
    const AusmInterface f = ausm_plus_up_interface(L, R, n, w, prm);
    const Vec2& u_up = f.M_half > 0.0 ? L.u : R.u;  // docs/method.md 5.3
    InterfaceFlux out;
    out.mass = f.mdot;
    out.momentum = f.mdot * u_up + f.p_half * n;
    return out;
}

}  // namespace fvpm
