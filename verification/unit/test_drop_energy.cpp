// Energy sums of harness/drop_energy.hpp (stability case): the surface term on a lattice whose
// free-surface polygon is known, the Tait internal energy against its definition de/drho = p/rho^2.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "harness/drop_energy.hpp"

using namespace fvpm;
using namespace fvpm::verify;

TEST_CASE("cohesion energy of a square lattice is sigma times the ring of edge centres", "[drop_energy]") {
  // R = dx: every edge particle's exposed arc ends at its two edge neighbours, so the vertex
  // pairs are the consecutive edge particles: perimeter 4 (n - 1) dx.
  const int n = 6;
  const double dx = 0.1, sigma = 2.5;
  std::vector<double> x, y, R;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) { x.push_back(a * dx); y.push_back(b * dx); R.push_back(dx); }
  REQUIRE(cohesion_energy(x, y, R, sigma) == Approx(sigma * 4.0 * (n - 1) * dx).epsilon(1e-12));
}

TEST_CASE("cohesion energy of two overlapping discs counts both vertices", "[drop_energy]") {
  // Two circles at distance d < 2R meet at two vertices, one either side of the centre line.
  const std::vector<double> x{0.0, 0.7}, y{0.0, 0.0}, R{0.5, 0.5};
  REQUIRE(cohesion_energy(x, y, R, 1.0) == Approx(2.0 * 0.7).epsilon(1e-14));
}

TEST_CASE("Tait internal energy: zero at rho0, de/drho = p / rho^2", "[drop_energy]") {
  const TaitEOS eos{1.0, 10.0};
  REQUIRE(tait_internal_energy(eos, 1.0) == 0.0);
  for (double rho : {0.98, 0.995, 1.003, 1.02}) {
    const double h = 1e-6;
    const double de = (tait_internal_energy(eos, rho + h) - tait_internal_energy(eos, rho - h)) / (2 * h);
    REQUIRE(de == Approx(eos.pressure(rho) / (rho * rho)).epsilon(1e-6));
    REQUIRE(tait_internal_energy(eos, rho) > 0.0);  // rho0 is the minimum
  }
}
