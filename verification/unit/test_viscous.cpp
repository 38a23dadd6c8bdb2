// Viscous gradient, face traction, wall traction (docs/method.md 6, 4.1) and time-step limits (8.3).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "fvpm/hydrostatic.hpp"
#include "fvpm/surface_tension.hpp"
#include "fvpm/viscous.hpp"

using fvpm::GradientLSQ;
using fvpm::Mat2;
using fvpm::Vec2;

namespace {
std::mt19937_64 gen{987654321};
double uni(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); }
Mat2 random_mat(double s) {
    Mat2 A;
    A << uni(-s, s), uni(-s, s), uni(-s, s), uni(-s, s);
    return A;
}
}  // namespace

TEST_CASE("Gradient LSQ is exact for a linear velocity field on a random stencil", "[viscous]") {
    for (int trial = 0; trial < 50; ++trial) {
        const Mat2 A = random_mat(5.0);
        const Vec2 u0(uni(-1, 1), uni(-1, 1));
        const Vec2 xi(uni(-1, 1), uni(-1, 1));
        auto u = [&](const Vec2& x) -> Vec2 { return u0 + A * x; };
        GradientLSQ lsq, lsq_w;
        const int nn = 3 + trial % 10;
        for (int k = 0; k < nn; ++k) {
            const Vec2 xj = xi + Vec2(uni(-0.02, 0.02), uni(-0.02, 0.02));
            lsq.add(xj - xi, u(xj) - u(xi));
            lsq_w.add(xj - xi, u(xj) - u(xi), uni(0.1, 10.0));  // any positive weights
        }
        const Mat2 G = lsq.solve();
        const Mat2 Gw = lsq_w.solve();
        // scale: |A| ~ 5; u differences carry round-off ~1e-16 / 0.02
        REQUIRE((G - A).norm() <= 1e-10);
        REQUIRE((Gw - A).norm() <= 1e-10);
    }
}

TEST_CASE("Gradient LSQ convention (grad u)_ab = du_a/dx_b", "[viscous]") {
    // u = (a y, 0): du_x/dy = a is entry (0,1)
    const double a = 3.0;
    GradientLSQ lsq;
    for (const Vec2& r : {Vec2(1, 0), Vec2(0, 1), Vec2(-1, 0.5), Vec2(0.3, -0.7)}) lsq.add(r, Vec2(a * r.y(), 0.0));
    const Mat2 G = lsq.solve();
    REQUIRE(G(0, 1) == Approx(a).epsilon(1e-14));
    REQUIRE(std::abs(G(1, 0)) <= 1e-14);
    REQUIRE(std::abs(G(0, 0)) <= 1e-14);
    REQUIRE(std::abs(G(1, 1)) <= 1e-14);
}

TEST_CASE("Gradient LSQ returns zero for a singular stencil", "[viscous]") {
    GradientLSQ empty;
    REQUIRE(empty.solve() == Mat2::Zero());
    GradientLSQ one;
    one.add(Vec2(0.1, 0.2), Vec2(1.0, 2.0));
    REQUIRE(one.solve() == Mat2::Zero());
    GradientLSQ line;  // three collinear points (and the opposite one)
    for (double s : {0.1, -0.2, 0.35}) line.add(s * Vec2(0.6, 0.8), Vec2(s, 2 * s));
    REQUIRE(line.solve() == Mat2::Zero());
    // two independent directions are enough
    GradientLSQ two;
    two.add(Vec2(0.1, 0.0), Vec2(0.1, 0.2));
    two.add(Vec2(0.05, 0.1), Vec2(0.05 + 0.3, 0.1 + 0.4));
    const Mat2 G = two.solve();
    Mat2 A;  // u = A r with A(:,0) = (1, 2), A r2 = (0.35, 0.5) => A(:,1) = (3, 4)
    A << 1, 3, 2, 4;
    REQUIRE((G - A).norm() <= 1e-12);
}

TEST_CASE("Face traction of a uniform shear flow u = (a y, 0), normal (0,1)", "[viscous]") {
    const double mu = 1.3e-3, a = 2.5, dx = 0.01, beta_len = 0.008;
    const Vec2 xi(0.2, 0.1), xj(0.2, 0.1 + dx);
    const Vec2 ui(a * xi.y(), 0.0), uj(a * xj.y(), 0.0);
    Mat2 Gex;
    Gex << 0, a, 0, 0;
    const Vec2 beta(0.0, beta_len);
    const Vec2 expected = mu * a * beta_len * Vec2(1.0, 0.0);
    const Vec2 t = fvpm::viscous_face_traction(Gex, Gex, xi, xj, ui, uj, beta, mu);
    REQUIRE(t.x() == Approx(expected.x()).epsilon(1e-12));
    REQUIRE(std::abs(t.y()) <= 1e-15);
    // the compact correction recovers the normal derivative even with unknown (zero) gradients
    const Vec2 t0 = fvpm::viscous_face_traction(Mat2::Zero(), Mat2::Zero(), xi, xj, ui, uj, beta, mu);
    REQUIRE(t0.x() == Approx(expected.x()).epsilon(1e-12));
    // and replaces a wrong normal derivative in G_i, G_j (odd-even decoupling guard)
    Mat2 Gbad = Gex;
    Gbad(0, 1) = -7.0;
    const Vec2 tb = fvpm::viscous_face_traction(Gbad, Gbad, xi, xj, ui, uj, beta, mu);
    REQUIRE(tb.x() == Approx(expected.x()).epsilon(1e-12));
    // oblique face, exact gradient: tau.beta with tau = mu a [[0,1],[1,0]]
    const Vec2 xk = xi + Vec2(0.006, 0.008);
    const Vec2 uk(a * xk.y(), 0.0);
    const Vec2 bk(0.3 * beta_len, 0.5 * beta_len);
    const Vec2 tk = fvpm::viscous_face_traction(Gex, Gex, xi, xk, ui, uk, bk, mu);
    REQUIRE(tk.x() == Approx(mu * a * bk.y()).epsilon(1e-12));
    REQUIRE(tk.y() == Approx(mu * a * bk.x()).epsilon(1e-12));
}

TEST_CASE("Face traction: rigid rotation is stress free, dilatation gives the bulk term", "[viscous]") {
    const double mu = 0.02, w = 4.0, d = 1.5;
    const Vec2 xi(0.1, -0.3), xj(0.13, -0.26), beta(0.01, -0.02);
    Mat2 Wr;  // u = w (-y, x)
    Wr << 0, -w, w, 0;
    const Vec2 tr = fvpm::viscous_face_traction(Wr, Wr, xi, xj, Wr * xi, Wr * xj, beta, mu);
    REQUIRE(tr.norm() <= 1e-15);
    // u = d x: G = d I, tau = 2 mu d I - (2/3) mu (2 d) I = (2/3) mu d I
    const Mat2 D = d * Mat2::Identity();
    const Vec2 td = fvpm::viscous_face_traction(D, D, xi, xj, D * xi, D * xj, beta, mu);
    REQUIRE(td.x() == Approx((2.0 / 3.0) * mu * d * beta.x()).epsilon(1e-12));
    REQUIRE(td.y() == Approx((2.0 / 3.0) * mu * d * beta.y()).epsilon(1e-12));
}

TEST_CASE("Face traction is exactly antisymmetric under i <-> j, beta -> -beta", "[viscous]") {
    for (int k = 0; k < 500; ++k) {
        const Mat2 Gi = random_mat(10.0), Gj = random_mat(10.0);
        const Vec2 xi(uni(-1, 1), uni(-1, 1));
        const Vec2 xj = xi + Vec2(uni(-0.03, 0.03), uni(-0.03, 0.03));
        const Vec2 ui(uni(-1, 1), uni(-1, 1)), uj(uni(-1, 1), uni(-1, 1));
        const Vec2 beta(uni(-0.01, 0.01), uni(-0.01, 0.01));
        const double mu = uni(1e-4, 1.0);
        const Vec2 tij = fvpm::viscous_face_traction(Gi, Gj, xi, xj, ui, uj, beta, mu);
        const Vec2 tji = fvpm::viscous_face_traction(Gj, Gi, xj, xi, uj, ui, -beta, mu);
        REQUIRE(tij.x() == -tji.x());
        REQUIRE(tij.y() == -tji.y());
    }
}

TEST_CASE("Wall traction opposes slip, ignores normal motion, follows the wall", "[viscous]") {
    const double mu = 1e-3, delta = 0.005, L = 0.01;
    const Vec2 n_b(0.0, -1.0);  // wall below the particle
    // particle sliding in +x over a fixed wall: force in -x, magnitude mu u L / delta
    const Vec2 f = fvpm::wall_traction(Vec2(0.2, 0.0), Vec2::Zero(), n_b, delta, L, mu);
    REQUIRE(f.x() == Approx(-mu * 0.2 * L / delta).epsilon(1e-14));
    REQUIRE(f.y() == 0.0);
    // the normal velocity component exerts no shear
    const Vec2 fn = fvpm::wall_traction(Vec2(0.2, 0.7), Vec2::Zero(), n_b, delta, L, mu);
    REQUIRE(fn.x() == Approx(f.x()).epsilon(1e-14));
    REQUIRE(std::abs(fn.y()) <= 1e-18);
    // a wall moving faster than the particle drags it forward
    const Vec2 fw = fvpm::wall_traction(Vec2(0.2, 0.0), Vec2(0.5, 0.0), n_b, delta, L, mu);
    REQUIRE(fw.x() > 0.0);
    REQUIRE(fw.x() == Approx(mu * 0.3 * L / delta).epsilon(1e-13));
    // co-moving: no force; oblique wall normal
    REQUIRE(fvpm::wall_traction(Vec2(0.5, 0.0), Vec2(0.5, 0.0), n_b, delta, L, mu).norm() == 0.0);
    const Vec2 nb2 = Vec2(1.0, 1.0).normalized();
    const Vec2 fo = fvpm::wall_traction(Vec2(1.0, 0.0), Vec2::Zero(), nb2, delta, L, mu);
    REQUIRE(std::abs(fo.dot(nb2)) <= 1e-18);
    REQUIRE(fo.dot(Vec2(1.0, 0.0)) < 0.0);  // decelerates the slip
    REQUIRE(fo.norm() == Approx(mu * std::sqrt(0.5) * L / delta).epsilon(1e-13));
}

TEST_CASE("Time-step limits (docs/method.md 8.3)", "[viscous]") {
    const double inf = std::numeric_limits<double>::infinity();
    REQUIRE(fvpm::dt_viscous(1000.0, 0.01, 0.1) == Approx(0.125 * 1000.0 * 1e-4 / 0.1).epsilon(1e-14));
    REQUIRE(fvpm::dt_viscous(1000.0, 0.01, 0.1, 0.25) == Approx(0.25).epsilon(1e-14));
    REQUIRE(fvpm::dt_viscous(1000.0, 0.01, 0.0) == inf);
    REQUIRE(fvpm::dt_capillary(1000.0, 0.01, 0.07) ==
            Approx(std::sqrt(1000.0 * 1e-6 / (2.0 * 3.141592653589793 * 0.07))).epsilon(1e-14));
    REQUIRE(fvpm::dt_capillary(1000.0, 0.01, 0.0) == inf);
    REQUIRE(fvpm::dt_gravity(0.01, 9.81) == Approx(0.25 * std::sqrt(0.01 / 9.81)).epsilon(1e-14));
    REQUIRE(fvpm::dt_gravity(0.01, -9.81) == Approx(0.25 * std::sqrt(0.01 / 9.81)).epsilon(1e-14));
    REQUIRE(fvpm::dt_gravity(0.01, 0.0) == inf);
    // scaling: capillary ~ dx^1.5, viscous ~ dx^2
    REQUIRE(fvpm::dt_capillary(1000.0, 0.04, 0.07) / fvpm::dt_capillary(1000.0, 0.01, 0.07) == Approx(8.0).epsilon(1e-13));
    REQUIRE(fvpm::dt_viscous(1000.0, 0.02, 0.1) / fvpm::dt_viscous(1000.0, 0.01, 0.1) == Approx(4.0).epsilon(1e-13));
}
