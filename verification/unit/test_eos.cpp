// Tait EOS (paper eq. 4, docs/method.md 2.1).
#include <catch2/catch.hpp>

#include <cmath>

#include "fvpm/eos.hpp"

using fvpm::TaitEOS;

TEST_CASE("Tait EOS: zero ambient pressure and reference sound speed", "[eos]") {
    const TaitEOS eos{1000.0, 10.0};
    REQUIRE(eos.gamma == 7.0);
    REQUIRE(eos.pressure(1000.0) == 0.0);
    REQUIRE(eos.sound_speed(1000.0) == 10.0);
    REQUIRE(eos.density(0.0) == 1000.0);
    REQUIRE(eos.stiffness() == Approx(1000.0 * 100.0 / 7.0).epsilon(1e-15));
}

TEST_CASE("Tait EOS: values against hand-computed eq. (4)", "[eos]") {
    const TaitEOS eos{1000.0, 10.0};
    // B ((1.01)^7 - 1), B = rho0 c0^2 / 7; c0 (1.01)^3
    REQUIRE(eos.pressure(1010.0) == Approx(1030.5050301001436).epsilon(1e-13));
    REQUIRE(eos.pressure(990.0) == Approx(-970.4950299001441).epsilon(1e-13));
    REQUIRE(eos.sound_speed(1010.0) == Approx(10.30301).epsilon(1e-13));
    // gamma = 1 reduces to the linear law p = c0^2 (rho - rho0), c = c0
    const TaitEOS lin{998.0, 20.0, 1.0};
    REQUIRE(lin.pressure(1003.0) == Approx(400.0 * 5.0).epsilon(1e-12));
    REQUIRE(lin.sound_speed(1200.0) == 20.0);
}

TEST_CASE("Tait EOS: c^2 = dp/drho", "[eos]") {
    const TaitEOS eos{1000.0, 15.0};
    for (double rho : {950.0, 1000.0, 1013.0, 1080.0}) {
        const double h = 1e-3;
        const double dpdrho = (eos.pressure(rho + h) - eos.pressure(rho - h)) / (2.0 * h);
        const double c = eos.sound_speed(rho);
        REQUIRE(c * c == Approx(dpdrho).epsilon(1e-7));
    }
}

TEST_CASE("Tait EOS: round trips density <-> pressure", "[eos]") {
    const TaitEOS eos{1000.0, 12.5};
    for (double rho = 900.0; rho <= 1100.0; rho += 7.3) {
        REQUIRE(eos.density(eos.pressure(rho)) == Approx(rho).epsilon(1e-14));
    }
    for (double p : {-5000.0, -1.0, 0.0, 3.0, 1234.5, 20000.0}) {
        REQUIRE(eos.pressure(eos.density(p)) == Approx(p).epsilon(1e-12).margin(1e-9));
    }
    // monotone increasing
    REQUIRE(eos.pressure(1000.1) > eos.pressure(1000.0));
    REQUIRE(eos.pressure(999.9) < 0.0);
}
