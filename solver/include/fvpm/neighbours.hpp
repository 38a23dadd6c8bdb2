#pragma once
// Cell-list neighbour search: pairs (i, j), i != j, with |x_i - x_j| < R_i + R_j.
// Neighbour lists are CSR, sorted by j, and symmetric; rev[] gives the slot of i in j's list.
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

// O(N) cell list with cell size 2 max R. Deterministic for any thread count.
void build_neighbours(const std::vector<double>& x, const std::vector<double>& y,
                      const std::vector<double>& R, NeighbourList& out);

// O(N^2) reference, for tests.
void build_neighbours_brute(const std::vector<double>& x, const std::vector<double>& y,
                            const std::vector<double>& R, NeighbourList& out);

}  // namespace fvpm
