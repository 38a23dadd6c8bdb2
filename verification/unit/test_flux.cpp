// AUSM+-up moving-interface flux (docs/method.md section 5; Liou 2006 JCP 214).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "fvpm/flux.hpp"

using fvpm::AusmParams;
using fvpm::FaceState;
using fvpm::InterfaceFlux;
using fvpm::Vec2;

namespace {

struct RandomStates {
    std::mt19937_64 gen{20240611};
    double uni(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); }
    // umax in units of c: sub- or supersonic
    FaceState state(double umax) {
        const double c = uni(8.0, 12.0);
        return FaceState{uni(950.0, 1050.0), Vec2(uni(-umax, umax) * c, uni(-umax, umax) * c),
                         uni(-2000.0, 2000.0), c};
    }
    Vec2 normal() {
        const double t = uni(0.0, 6.283185307179586);
        return Vec2(std::cos(t), std::sin(t));
    }
};

FaceState at_rest(double rho, double p, double c) { return FaceState{rho, Vec2::Zero(), p, c}; }

}  // namespace

TEST_CASE("AUSM split polynomials: consistency identities (Liou eqs. 18-24)", "[flux]") {
    const double beta = 1.0 / 8.0;
    for (double alpha : {-0.75, 0.0, 3.0 / 16.0}) {
        for (double M = -2.5; M <= 2.5; M += 0.0625) {
            // M4+ + M4- = M, P5+ + P5- = 1
            REQUIRE(fvpm::ausm_m4_plus(M, beta) + fvpm::ausm_m4_minus(M, beta) == Approx(M).margin(1e-15));
            REQUIRE(fvpm::ausm_p5_plus(M, alpha) + fvpm::ausm_p5_minus(M, alpha) == Approx(1.0).margin(1e-15));
            // symmetry by construction
            REQUIRE(fvpm::ausm_m4_minus(M, beta) == -fvpm::ausm_m4_plus(-M, beta));
            REQUIRE(fvpm::ausm_p5_minus(M, alpha) == fvpm::ausm_p5_plus(-M, alpha));
        }
        // continuity at the sonic points
        REQUIRE(fvpm::ausm_m4_plus(1.0 - 1e-12, beta) == Approx(1.0).margin(1e-10));
        REQUIRE(fvpm::ausm_m4_plus(-1.0 + 1e-12, beta) == Approx(0.0).margin(1e-10));
        REQUIRE(fvpm::ausm_p5_plus(1.0 - 1e-12, alpha) == Approx(1.0).margin(1e-10));
        REQUIRE(fvpm::ausm_p5_plus(-1.0 + 1e-12, alpha) == Approx(0.0).margin(1e-10));
        REQUIRE(fvpm::ausm_p5_plus(0.0, alpha) == 0.5);
    }
    // closed forms at M = 0, 0.5: M4+ = 1/4 (M+1)^2 + beta (M^2-1)^2, P5+ = 1/4 (M+1)^2 (2-M) + alpha M (M^2-1)^2
    REQUIRE(fvpm::ausm_m4_plus(0.0, beta) == Approx(0.25 + beta).epsilon(1e-15));
    REQUIRE(fvpm::ausm_m4_plus(0.5, beta) == Approx(0.5625 + beta * 0.5625).epsilon(1e-15));
    REQUIRE(fvpm::ausm_p5_plus(0.5, 0.1) == Approx(0.5625 * 1.5 + 0.1 * 0.5 * 0.5625).epsilon(1e-15));
    REQUIRE(fvpm::ausm_m4_plus(1.5, beta) == 1.5);
    REQUIRE(fvpm::ausm_m4_plus(-1.5, beta) == 0.0);
    REQUIRE(fvpm::ausm_p5_plus(-1.5, 0.1) == 0.0);
}

TEST_CASE("AUSM+-up: exact antisymmetry flux(L,R,n,w) = -flux(R,L,-n,-w)", "[flux]") {
    RandomStates rs;
    const AusmParams prm;
    int n_checked = 0;
    for (double umax : {0.02, 0.2, 0.9, 2.0}) {
        for (int k = 0; k < 200; ++k) {
            const FaceState L = rs.state(umax), R = rs.state(umax);
            const Vec2 n = rs.normal();
            const double w = rs.uni(-umax, umax) * 10.0;
            const InterfaceFlux f = fvpm::ausm_plus_up_flux(L, R, n, w, prm);
            const InterfaceFlux g = fvpm::ausm_plus_up_flux(R, L, -n, -w, prm);
            REQUIRE(f.mass == -g.mass);
            REQUIRE(f.momentum.x() == -g.momentum.x());
            REQUIRE(f.momentum.y() == -g.momentum.y());
            const auto a = fvpm::ausm_plus_up_interface(L, R, n, w, prm);
            const auto b = fvpm::ausm_plus_up_interface(R, L, -n, -w, prm);
            REQUIRE(a.p_half == b.p_half);
            REQUIRE(a.mdot == -b.mdot);
            ++n_checked;
        }
    }
    REQUIRE(n_checked == 800);
}

TEST_CASE("AUSM+-up: equal states moving with the interface give mass 0 and momentum p n exactly", "[flux]") {
    RandomStates rs;
    for (int k = 0; k < 300; ++k) {
        const FaceState S = rs.state(0.5);
        const Vec2 n = rs.normal();
        const double w = S.u.dot(n);  // u.n = w: no flow through the moving interface
        const InterfaceFlux f = fvpm::ausm_plus_up_flux(S, S, n, w);
        REQUIRE(f.mass == 0.0);
        REQUIRE(f.momentum.x() == S.p * n.x());
        REQUIRE(f.momentum.y() == S.p * n.y());
    }
    // ... but a moving uniform state through a fixed interface carries rho u.n and rho u u.n + p n
    const FaceState S{1000.0, Vec2(0.3, -0.1), 50.0, 10.0};
    const Vec2 n(1.0, 0.0);
    const InterfaceFlux f = fvpm::ausm_plus_up_flux(S, S, n, 0.0);
    REQUIRE(f.mass == Approx(300.0).epsilon(1e-12));
    REQUIRE(f.momentum.x() == Approx(300.0 * 0.3 + 50.0).epsilon(1e-12));
    REQUIRE(f.momentum.y() == Approx(300.0 * -0.1).epsilon(1e-12));
}

TEST_CASE("AUSM+-up: Galilean invariance (to round-off)", "[flux]") {
    RandomStates rs;
    for (int k = 0; k < 300; ++k) {
        const double umax = k < 150 ? 0.1 : 1.5;
        const FaceState L = rs.state(umax), R = rs.state(umax);
        const Vec2 n = rs.normal();
        const double w = rs.uni(-1.0, 1.0);
        const Vec2 U(rs.uni(-3.0, 3.0), rs.uni(-3.0, 3.0));
        FaceState L2 = L, R2 = R;
        L2.u += U;
        R2.u += U;
        const InterfaceFlux f = fvpm::ausm_plus_up_flux(L, R, n, w);
        const InterfaceFlux g = fvpm::ausm_plus_up_flux(L2, R2, n, w + U.dot(n));
        const double mscale = 1000.0 * 20.0;  // rho * (|u| + c)
        REQUIRE(std::abs(g.mass - f.mass) <= 1e-12 * mscale);
        const Vec2 expected = f.momentum + f.mass * U;
        const double pscale = mscale * 30.0 + 2000.0;
        REQUIRE((g.momentum - expected).norm() <= 1e-12 * pscale);
    }
}

TEST_CASE("AUSM+-up: supersonic limit is pure upwind", "[flux]") {
    const Vec2 n = Vec2(3.0, 4.0) / 5.0;
    const double w = 0.7;
    const FaceState L{1010.0, Vec2(30.0, 40.0), 300.0, 10.0};   // u.n = 50
    const FaceState R{990.0, Vec2(24.0, 32.0), -200.0, 11.0};   // u.n = 40
    {
        const InterfaceFlux f = fvpm::ausm_plus_up_flux(L, R, n, w);
        const double qL = 50.0 - w;
        REQUIRE(f.mass == Approx(L.rho * qL).epsilon(1e-13));
        const Vec2 m = L.rho * qL * L.u + L.p * n;
        REQUIRE(f.momentum.x() == Approx(m.x()).epsilon(1e-13));
        REQUIRE(f.momentum.y() == Approx(m.y()).epsilon(1e-13));
        REQUIRE(fvpm::ausm_plus_up_interface(L, R, n, w).p_half == Approx(L.p).epsilon(1e-13));
    }
    {  // flow in the -n direction: right state upwind
        FaceState L2 = L, R2 = R;
        L2.u = -L.u;
        R2.u = -R.u;
        const InterfaceFlux f = fvpm::ausm_plus_up_flux(L2, R2, n, w);
        const double qR = -40.0 - w;
        REQUIRE(f.mass == Approx(R2.rho * qR).epsilon(1e-13));
        const Vec2 m = R2.rho * qR * R2.u + R2.p * n;
        REQUIRE(f.momentum.x() == Approx(m.x()).epsilon(1e-13));
        REQUIRE(f.momentum.y() == Approx(m.y()).epsilon(1e-13));
    }
}

TEST_CASE("AUSM+-up: pressure jump at rest drives mass from high to low pressure (M_p, eq. 73)", "[flux]") {
    const AusmParams prm;
    const Vec2 n = Vec2(1.0, 1.0).normalized();
    const FaceState hi = at_rest(1002.0, 150.0, 10.0);
    const FaceState lo = at_rest(998.0, -50.0, 10.2);
    const auto a = fvpm::ausm_plus_up_interface(hi, lo, n, 0.0, prm);
    REQUIRE(a.mdot > 0.0);  // L -> R
    REQUIRE(a.p_half > lo.p);
    REQUIRE(a.p_half < hi.p);
    REQUIRE(a.p_half == Approx(0.5 * (hi.p + lo.p)).epsilon(1e-14));  // P5(0) = 1/2, p_u = 0
    // hand-evaluated eq. 73/74: M_half = M_p = -(K_p/f_a)(p_R - p_L)/(rho_1/2 a^2), f_a = M_inf (2 - M_inf)
    const double ah = 10.1, fa = 0.05 * 1.95;
    const double Mp = -(0.25 / fa) * (lo.p - hi.p) / (1000.0 * ah * ah);
    REQUIRE(a.M_half == Approx(Mp).epsilon(1e-12));
    REQUIRE(a.mdot == Approx(ah * Mp * hi.rho).epsilon(1e-12));
    const InterfaceFlux f = fvpm::ausm_plus_up_flux(hi, lo, n, 0.0, prm);
    REQUIRE(f.mass == a.mdot);
    REQUIRE(f.momentum.x() == a.p_half * n.x());
    REQUIRE(f.momentum.y() == a.p_half * n.y());
    // reversed jump: flow R -> L, upwind density is R's
    const auto b = fvpm::ausm_plus_up_interface(lo, hi, n, 0.0, prm);
    REQUIRE(b.mdot < 0.0);
    REQUIRE(b.mdot == Approx(-ah * Mp * hi.rho).epsilon(1e-12));
}

TEST_CASE("AUSM+-up: velocity diffusion p_u raises the pressure of converging flow", "[flux]") {
    const Vec2 n(1.0, 0.0);
    const FaceState L{1000.0, Vec2(0.2, 0.0), 10.0, 10.0};
    const FaceState R{1000.0, Vec2(-0.2, 0.0), 10.0, 10.0};
    const auto conv = fvpm::ausm_plus_up_interface(L, R, n, 0.0);
    REQUIRE(conv.p_half > 10.0);
    REQUIRE(conv.mdot == 0.0);  // symmetric collision: M4+(M) + M4-(-M) = 0 exactly
    const auto div = fvpm::ausm_plus_up_interface(R, L, n, 0.0);
    REQUIRE(div.p_half < 10.0);
    // p_half = P5+(M) p + P5-(-M) p + p_u = 2 P5+(M) p + p_u,
    // p_u = -K_u P5+(M) P5-(-M) (2 rho) f_a a (u_R - u_L); M = 0.02, f_a = M_inf(2 - M_inf)
    const double M = 0.02, fa = 0.05 * 1.95, alpha = (3.0 / 16.0) * (-4.0 + 5.0 * fa * fa);
    const double P5 = 0.25 * (M + 1) * (M + 1) * (2 - M) + alpha * M * (M * M - 1) * (M * M - 1);
    const double pu = -0.75 * P5 * P5 * 2000.0 * fa * 10.0 * (-0.4);
    REQUIRE(conv.p_half == Approx(2.0 * P5 * 10.0 + pu).epsilon(1e-13));
}

TEST_CASE("AUSM+-up: mirror state at a fixed wall gives zero mass flux", "[flux]") {
    RandomStates rs;
    for (int k = 0; k < 100; ++k) {
        const FaceState S = rs.state(0.3);
        const Vec2 n = rs.normal();
        FaceState M = S;
        M.u = S.u - 2.0 * S.u.dot(n) * n;  // docs/method.md 4.1 with x_b = 0
        const auto a = fvpm::ausm_plus_up_interface(S, M, n, 0.0);
        REQUIRE(std::abs(a.mdot) <= 1e-12 * S.rho * S.c);
        // impinging flow raises the wall pressure (sign of p_b ~ p + rho c u.n; AUSM+-up scales it by ~f_a)
        if (S.u.dot(n) > 1e-3) REQUIRE(a.p_half > S.p);
        if (S.u.dot(n) < -1e-3) REQUIRE(a.p_half < S.p);
    }
}
