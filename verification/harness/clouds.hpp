#pragma once
// Test-cloud generators for the geometry verification (beta_closure case, unit tests).
// Deterministic on every platform: std::mt19937_64 output is fixed by the standard, and the
// mapping to doubles is explicit ((rng() >> 11) * 2^-53), never std::uniform_real_distribution,
// whose output is implementation-defined. Only +, -, *, / and sqrt (correctly rounded) are used.
#include <cstdint>
#include <random>
#include <vector>

#include "fvpm/solids.hpp"
#include "fvpm/vec2.hpp"

namespace fvpm::verify {

// Uniform numbers in [0, 1) with 53 random bits.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  double uniform() { return static_cast<double>(g_() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  // Uniform in the unit disc, by rejection from the square [-1, 1)^2.
  Vec2 in_unit_disc() {
    for (;;) {
      const double u = 2.0 * uniform() - 1.0, v = 2.0 * uniform() - 1.0;
      if (u * u + v * v < 1.0) return Vec2(u, v);
    }
  }

 private:
  std::mt19937_64 g_;
};

enum class Lattice { square, hexagonal };

// Particle centres and support radii. Lattice clouds also carry their integer lattice indices
// (square: x = c + (i, j) dx; hexagonal, axial: x = c + i a1 + j a2 with a1 = dx (1, 0),
// a2 = dx (1/2, sqrt(3)/2)), so tests can reason about lattice neighbours exactly.
struct Cloud {
  std::vector<double> x, y, R;
  std::vector<int> li, lj;  // lattice indices (empty for random clouds)
  bool has_lattice() const { return !li.empty(); }
  int size() const { return static_cast<int>(x.size()); }
};

// Clip region: a disc, an axis-aligned square or an annulus, centred at `centre`.
struct Region {
  enum class Kind { disc, square, annulus };
  Kind kind = Kind::disc;
  Vec2 centre{0.0, 0.0};
  double outer = 1.0;  // disc / annulus: outer radius; square: half side
  double inner = 0.0;  // annulus: inner radius
  static Region disc(const Vec2& c, double r) { return {Kind::disc, c, r, 0.0}; }
  static Region square(const Vec2& c, double half_side) { return {Kind::square, c, half_side, 0.0}; }
  static Region annulus(const Vec2& c, double r_in, double r_out) { return {Kind::annulus, c, r_out, r_in}; }
  bool contains(double x, double y) const;  // closed region
  double area() const;
};

// Lattice points of spacing dx, origin at the region centre, inside the region; R = R_over_dx dx.
Cloud lattice_cloud(Lattice lattice, double dx, const Region& region, double R_over_dx);

// Moves every particle by a displacement uniform in the disc of radius fraction * dx.
void jitter(Cloud& c, double dx, double fraction, std::uint64_t seed);

// Multiplies every radius by a factor uniform in [1 - fraction, 1 + fraction).
void vary_radii(Cloud& c, double fraction, std::uint64_t seed);

// n centres uniform in the region; radii R_over_dx dx (1 + R_variation u), u uniform in [-1, 1).
Cloud random_cloud(int n, const Region& region, double dx, double R_over_dx, double R_variation,
                   std::uint64_t seed);

// Removes particles whose centre is not strictly in the fluid (distance <= margin from a solid
// or inside it). Distances are computed here, independently of the solver.
void remove_inside(Cloud& c, const Solids& solids, double margin = 0.0);

// Rigid motion x -> Q(angle) x + shift of a cloud and of solids (normals rotated too).
Cloud moved(const Cloud& c, double angle, const Vec2& shift);
Solids moved(const Solids& s, double angle, const Vec2& shift);

}  // namespace fvpm::verify
