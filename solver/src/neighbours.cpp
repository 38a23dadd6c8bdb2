#include "fvpm/neighbours.hpp"
#include "fvpm/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <omp.h>

#include <fmt/format.h>

#include "fvpm/errors.hpp"

namespace fvpm {
namespace {

// Turns per-particle candidate lists into CSR with sorted rows and the reverse slot index.
// One candidate scan: each thread emits the rows of its block of particles into its own buffer
// and counts them, then (after the prefix sum) copies its rows into place and sorts them. A row
// depends only on its particle, so the lists are the same for any thread count and blocking.
// The buffer is on the thread's own stack: in a vector of per-thread buffers the threads' headers
// share a cache line that every emitted candidate writes (reference/cost.md 9.11).
template <class ForEachCandidate>
void fill_csr(int n, ForEachCandidate&& candidates, NeighbourList& out) {
  out.offset.assign(n + 1, 0);
  parallel_team(n, [&] {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const int lo = static_cast<int>(static_cast<long long>(n) * t / nt);
    const int hi = static_cast<int>(static_cast<long long>(n) * (t + 1) / nt);
    std::vector<std::int32_t> rows;
    rows.reserve(out.index.size() * (hi - lo) / std::max(n, 1) + 64);  // the old list's size: a guess
    for (int i = lo; i < hi; ++i) {
      const std::size_t before = rows.size();
      candidates(i, [&](int j) { rows.push_back(j); });
      out.offset[i + 1] = static_cast<std::int32_t>(rows.size() - before);
    }
#pragma omp barrier
#pragma omp single
    {
      for (int i = 0; i < n; ++i) out.offset[i + 1] += out.offset[i];
      out.index.resize(out.offset[n]);
      out.rev.resize(out.offset[n]);
    }
    std::copy(rows.begin(), rows.end(), out.index.begin() + out.offset[lo]);
    for (int i = lo; i < hi; ++i)
      std::sort(out.index.begin() + out.offset[i], out.index.begin() + out.offset[i + 1]);
  });
  parallel_for(n, [&](int i) {
    for (int s = out.offset[i]; s < out.offset[i + 1]; ++s) {
      const int j = out.index[s];
      const auto first = out.index.begin() + out.offset[j];
      const auto last = out.index.begin() + out.offset[j + 1];
      out.rev[s] = static_cast<std::int32_t>(std::lower_bound(first, last, i) - out.index.begin());
    }
  });
}

inline bool near(const std::vector<double>& x, const std::vector<double>& y,
                 const std::vector<double>& R, int i, int j, double skin) {
  return supports_overlap(x[j] - x[i], y[j] - y[i], R[i] + skin, R[j]);
}

// One cell list per size class of particles. On a graded cloud (radii over a factor 2^L) a
// single list with cells of the largest support diameter puts thousands of fine particles in
// each cell near the body; here class c holds the particles with 2 R + skin <= h0 2^c
// (h0 = 2 R_min + skin) in cells of that size, and a particle scans, in every class, only the
// rings of cells that reach R_i + R_max(class) + skin: 3 x 3 cells in its own class and in the
// coarser ones, more rings only when it is itself coarser than the class.
struct CellGrid {
  double x0 = 0, y0 = 0, h = 0, rmax = 0;
  int nx = 1, ny = 1;
  std::vector<int> start, members;  // counting sort of the class's particles by cell
};

CellGrid cell_grid(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& R,
                   const std::vector<int>& ids, double h) {
  CellGrid g;
  double xmax = x[ids[0]], ymax = y[ids[0]];
  g.x0 = xmax; g.y0 = ymax;
  for (int i : ids) {
    g.x0 = std::min(g.x0, x[i]); xmax = std::max(xmax, x[i]);
    g.y0 = std::min(g.y0, y[i]); ymax = std::max(ymax, y[i]);
    g.rmax = std::max(g.rmax, R[i]);
  }
  if (!std::isfinite(xmax - g.x0) || !std::isfinite(ymax - g.y0))  // the cell count below would be NaN
    throw InstabilityError(fmt::format("neighbour search: the particles span ({:.3g}, {:.3g}) to ({:.3g}, {:.3g}) m",
                                       g.x0, g.y0, xmax, ymax));
  const double m = static_cast<double>(ids.size());
  // Cells enlarged if the box would need far more cells than the class has particles.
  while ((std::floor((xmax - g.x0) / h) + 1) * (std::floor((ymax - g.y0) / h) + 1) > 4.0 * m + 16) h *= 2.0;
  g.h = h;
  g.nx = static_cast<int>((xmax - g.x0) / h) + 1;
  g.ny = static_cast<int>((ymax - g.y0) / h) + 1;
  std::vector<int> cell_of(ids.size());
  g.start.assign(static_cast<size_t>(g.nx) * g.ny + 1, 0);
  for (size_t k = 0; k < ids.size(); ++k) {
    const int cx = std::min(g.nx - 1, static_cast<int>((x[ids[k]] - g.x0) / h));
    const int cy = std::min(g.ny - 1, static_cast<int>((y[ids[k]] - g.y0) / h));
    cell_of[k] = cy * g.nx + cx;
    ++g.start[cell_of[k] + 1];
  }
  for (size_t c = 0; c + 1 < g.start.size(); ++c) g.start[c + 1] += g.start[c];
  g.members.resize(ids.size());
  std::vector<int> fill(g.start.begin(), g.start.end() - 1);
  for (size_t k = 0; k < ids.size(); ++k) g.members[fill[cell_of[k]]++] = ids[k];  // deterministic
  return g;
}

std::vector<CellGrid> size_class_grids(const std::vector<double>& x, const std::vector<double>& y,
                                       const std::vector<double>& R, double skin) {
  const double h0 = 2.0 * *std::min_element(R.begin(), R.end()) + skin;
  std::vector<std::vector<int>> ids;
  for (int i = 0; i < static_cast<int>(x.size()); ++i) {
    size_t c = 0;
    for (double h = h0; h < 2.0 * R[i] + skin && c < 60; h *= 2.0) ++c;
    if (ids.size() <= c) ids.resize(c + 1);
    ids[c].push_back(i);
  }
  std::vector<CellGrid> grids;
  for (size_t c = 0; c < ids.size(); ++c)
    if (!ids[c].empty()) grids.push_back(cell_grid(x, y, R, ids[c], std::ldexp(h0, static_cast<int>(c))));
  return grids;
}

}  // namespace

void build_neighbours_brute(const std::vector<double>& x, const std::vector<double>& y,
                            const std::vector<double>& R, NeighbourList& out, double skin) {
  const int n = static_cast<int>(x.size());
  fill_csr(n, [&](int i, auto&& emit) {
    for (int j = 0; j < n; ++j) if (j != i && near(x, y, R, i, j, skin)) emit(j);
  }, out);
}

void build_neighbours(const std::vector<double>& x, const std::vector<double>& y,
                      const std::vector<double>& R, NeighbourList& out, double skin) {
  const int n = static_cast<int>(x.size());
  if (n == 0) { out.offset.assign(1, 0); out.index.clear(); out.rev.clear(); return; }
  for (int i = 0; i < n; ++i)  // a NaN would slip through min/max below and index a random cell
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !(R[i] > 0.0) || !std::isfinite(R[i]))
      throw InstabilityError("neighbour search: particle " + std::to_string(i) +
                               " has a non-finite position or a non-positive radius");
  const std::vector<CellGrid> grids = size_class_grids(x, y, R, skin);
  fill_csr(n, [&](int i, auto&& emit) {
    for (const CellGrid& g : grids) {
      // j of this grid can overlap i only within reach; k rings of cells cover that distance
      const double reach = R[i] + g.rmax + skin;
      const double k = std::floor(reach / g.h) + 1.0;
      const double cx = std::floor((x[i] - g.x0) / g.h), cy = std::floor((y[i] - g.y0) / g.h);
      const double xlo = std::max(0.0, cx - k), xhi = std::min(g.nx - 1.0, cx + k);
      const double ylo = std::max(0.0, cy - k), yhi = std::min(g.ny - 1.0, cy + k);
      if (xlo > xhi || ylo > yhi) continue;  // the class's box is out of reach (and no int overflows)
      for (int qy = static_cast<int>(ylo); qy <= static_cast<int>(yhi); ++qy)
        for (int qx = static_cast<int>(xlo); qx <= static_cast<int>(xhi); ++qx) {
          const int c = qy * g.nx + qx;
          for (int m = g.start[c]; m < g.start[c + 1]; ++m) {
            const int j = g.members[m];
            if (j != i && near(x, y, R, i, j, skin)) emit(j);
          }
        }
    }
  }, out);
}

}  // namespace fvpm
