#pragma once
// Cell-list neighbour search: pairs (i, j), i != j, with |x_i - x_j| < R_i + R_j.
// Neighbour lists are CSR, sorted by j, and symmetric; rev[] gives the slot of i in j's list.
// With a skin > 0 the lists hold pairs with |x_i - x_j| < R_i + R_j + skin (a Verlet list that
// stays valid while no particle moves more than skin/2); users test the true overlap themselves.
#include <cstdint>
#include <vector>

namespace fvpm {

struct NeighbourList {
  std::vector<std::int32_t> offset;  // size N+1; slots of i are [offset[i], offset[i+1])
  std::vector<std::int32_t> index;   // neighbour j of each slot
  std::vector<std::int32_t> rev;     // slot of i in j's list, for each slot (i -> j)
  int size() const { return static_cast<int>(offset.size()) - 1; }
  int count(int i) const { return offset[i + 1] - offset[i]; }
};

// O(N) cell lists, one per size class of radii (cells of 2 R + skin of the class, so a graded
// cloud costs about what a uniform one does). Deterministic for any thread count.
void build_neighbours(const std::vector<double>& x, const std::vector<double>& y,
                      const std::vector<double>& R, NeighbourList& out, double skin = 0.0);

// O(N^2) reference, for tests.
void build_neighbours_brute(const std::vector<double>& x, const std::vector<double>& y,
                            const std::vector<double>& R, NeighbourList& out, double skin = 0.0);

// True when supports (x_i, R_i), (x_j, R_j) overlap (tangent supports do not interact).
inline bool supports_overlap(double dx, double dy, double Ri, double Rj) {
  const double s = Ri + Rj;
  return dx * dx + dy * dy < s * s;
}

}  // namespace fvpm
