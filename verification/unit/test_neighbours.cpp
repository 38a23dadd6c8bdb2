// Cell-list neighbour search (solver/src/neighbours.cpp) against the O(N^2) reference.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include <omp.h>

#include "fvpm/neighbours.hpp"

using fvpm::NeighbourList;

namespace {

struct Cloud {
  std::vector<double> x, y, R;
};

double uni(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

// Independent O(N^2) pair test written here (|x_i - x_j| < R_i + R_j, i != j).
std::vector<std::vector<int>> pairs_by_hand(const Cloud& c) {
  const int n = static_cast<int>(c.x.size());
  std::vector<std::vector<int>> p(n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      const double dx = c.x[j] - c.x[i], dy = c.y[j] - c.y[i], s = c.R[i] + c.R[j];
      if (dx * dx + dy * dy < s * s) p[i].push_back(j);
    }
  return p;
}

void check_consistent(const NeighbourList& nl, int n) {
  REQUIRE(nl.size() == n);
  REQUIRE(nl.offset[0] == 0);
  for (int i = 0; i < n; ++i) {
    for (int s = nl.offset[i]; s < nl.offset[i + 1]; ++s) {
      const int j = nl.index[s];
      REQUIRE(j != i);
      if (s > nl.offset[i]) REQUIRE(nl.index[s - 1] < j);  // sorted, no duplicates
      const int r = nl.rev[s];
      REQUIRE(r >= nl.offset[j]);
      REQUIRE(r < nl.offset[j + 1]);
      REQUIRE(nl.index[r] == i);  // symmetric, rev points back
      REQUIRE(nl.rev[r] == s);
    }
  }
}

void check_cloud(const Cloud& c) {
  const int n = static_cast<int>(c.x.size());
  NeighbourList cell, brute;
  fvpm::build_neighbours(c.x, c.y, c.R, cell);
  fvpm::build_neighbours_brute(c.x, c.y, c.R, brute);
  REQUIRE(cell.offset == brute.offset);
  REQUIRE(cell.index == brute.index);
  REQUIRE(cell.rev == brute.rev);
  check_consistent(cell, n);
  const auto hand = pairs_by_hand(c);
  for (int i = 0; i < n; ++i) {
    const std::vector<int> got(cell.index.begin() + cell.offset[i], cell.index.begin() + cell.offset[i + 1]);
    REQUIRE(got == hand[i]);
  }
}

}  // namespace

TEST_CASE("cell list equals brute force on random clouds", "[neighbours]") {
  std::mt19937_64 g(777);
  SECTION("uniform, equal radii") {
    Cloud c;
    for (int k = 0; k < 2000; ++k) { c.x.push_back(uni(g)); c.y.push_back(uni(g)); c.R.push_back(0.02); }
    check_cloud(c);
  }
  SECTION("uniform, radii varying by a factor 4") {
    Cloud c;
    for (int k = 0; k < 2000; ++k) {
      c.x.push_back(2 * uni(g) - 1);
      c.y.push_back(uni(g));
      c.R.push_back(0.01 + 0.03 * uni(g));
    }
    check_cloud(c);
  }
  SECTION("clusters far apart (sparse box: enlarged cells)") {
    Cloud c;
    for (int cl = 0; cl < 5; ++cl)
      for (int k = 0; k < 100; ++k) {
        c.x.push_back(cl * 37.0 + 0.2 * uni(g));
        c.y.push_back(cl * -11.0 + 0.2 * uni(g));
        c.R.push_back(0.02 + 0.01 * uni(g));
      }
    c.x.push_back(1e4); c.y.push_back(-1e4); c.R.push_back(0.05);
    check_cloud(c);
  }
  SECTION("graded lattice: radii over a factor 32 (five size classes), fine patch in a coarse bath") {
    // the impact scenes' layout: spacing and radius double level by level away from a corner
    Cloud c;
    const double dx = 0.005;
    for (int level = 0; level <= 5; ++level) {
      const double h = dx * (1 << level), lo = level == 0 ? 0.0 : 0.25 * (1 << (level - 1)), hi = 0.25 * (1 << level);
      for (double px = 0.5 * h; px < 6.0; px += h)
        for (double py = 0.5 * h; py < 6.0; py += h) {
          const double d = std::max(px, py);
          if (d < lo || (d >= hi && level < 5)) continue;
          c.x.push_back(px + 0.3 * h * (uni(g) - 0.5));
          c.y.push_back(py + 0.3 * h * (uni(g) - 0.5));
          c.R.push_back(1.5 * h * (1.0 + 1e-3 * uni(g)));
        }
    }
    REQUIRE(c.x.size() > 8000);
    check_cloud(c);
  }
  SECTION("all on one line, lattice with tangent pairs") {
    Cloud c;
    for (int k = 0; k < 300; ++k) { c.x.push_back(0.125 * k); c.y.push_back(2.0); c.R.push_back(0.125); }
    check_cloud(c);
    NeighbourList nl;
    fvpm::build_neighbours(c.x, c.y, c.R, nl);
    // spacing 0.125 = R: neighbours at distance R only; 2R = 0.25 is tangent and excluded
    for (int i = 1; i + 1 < 300; ++i) REQUIRE(nl.count(i) == 2);
  }
  SECTION("coincident and tiny clouds") {
    Cloud c;
    for (int k = 0; k < 5; ++k) { c.x.push_back(0.5); c.y.push_back(0.5); c.R.push_back(0.1); }
    check_cloud(c);
    Cloud one{{0.3}, {0.4}, {0.1}};
    check_cloud(one);
    Cloud none;
    NeighbourList nl;
    fvpm::build_neighbours(none.x, none.y, none.R, nl);
    REQUIRE(nl.size() == 0);
  }
}

TEST_CASE("neighbour lists are identical for 1 and 2 threads", "[neighbours]") {
  std::mt19937_64 g(99);
  Cloud c;
  for (int k = 0; k < 20000; ++k) { c.x.push_back(uni(g)); c.y.push_back(uni(g)); c.R.push_back(0.008 * (0.5 + uni(g))); }
  const int saved = omp_get_max_threads();
  NeighbourList a, b;
  omp_set_num_threads(1);
  fvpm::build_neighbours(c.x, c.y, c.R, a);
  omp_set_num_threads(2);
  fvpm::build_neighbours(c.x, c.y, c.R, b);
  omp_set_num_threads(saved);
  REQUIRE(a.offset == b.offset);
  REQUIRE(a.index == b.index);
  REQUIRE(a.rev == b.rev);
}

// A NaN coordinate anywhere (not only the first) raises the documented runtime_error: unchecked,
// it would slip past std::min/std::max and index a random cell (SIGSEGV).
TEST_CASE("neighbour search rejects non-finite input", "[neighbours]") {
  Cloud c{{0.0, NAN}, {0.0, 1.0}, {0.1, 0.1}};
  NeighbourList nl;
  REQUIRE_THROWS(fvpm::build_neighbours(c.x, c.y, c.R, nl));
}
