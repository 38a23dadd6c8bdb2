#include "fvpm/neighbours.hpp"
#include "fvpm/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <omp.h>

namespace fvpm {
namespace {

// Turns per-particle candidate lists into CSR with sorted rows and the reverse slot index.
// One candidate scan: each thread emits the rows of its block of particles into its own buffer
// and counts them, then (after the prefix sum) copies its rows into place and sorts them. A row
// depends only on its particle, so the lists are the same for any thread count and blocking.
template <class ForEachCandidate>
void fill_csr(int n, ForEachCandidate&& candidates, NeighbourList& out) {
  out.offset.assign(n + 1, 0);
  const int nthreads = n >= parallel_min_particles ? omp_get_max_threads() : 1;
  std::vector<std::vector<std::int32_t>> rows_of_thread(nthreads);
#pragma omp parallel num_threads(nthreads) if (nthreads > 1)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const int lo = static_cast<int>(static_cast<long long>(n) * t / nt);
    const int hi = static_cast<int>(static_cast<long long>(n) * (t + 1) / nt);
    std::vector<std::int32_t>& rows = rows_of_thread[t];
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
  }
#pragma omp parallel for schedule(static) if (n >= parallel_min_particles)
  for (int i = 0; i < n; ++i) {
    for (int s = out.offset[i]; s < out.offset[i + 1]; ++s) {
      const int j = out.index[s];
      const auto first = out.index.begin() + out.offset[j];
      const auto last = out.index.begin() + out.offset[j + 1];
      out.rev[s] = static_cast<std::int32_t>(std::lower_bound(first, last, i) - out.index.begin());
    }
  }
}

inline bool near(const std::vector<double>& x, const std::vector<double>& y,
                 const std::vector<double>& R, int i, int j, double skin) {
  return supports_overlap(x[j] - x[i], y[j] - y[i], R[i] + skin, R[j]);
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
      throw std::runtime_error("neighbour search: particle " + std::to_string(i) +
                               " has a non-finite position or a non-positive radius");
  double xmin = x[0], xmax = x[0], ymin = y[0], ymax = y[0], rmax = R[0];
  for (int i = 1; i < n; ++i) {
    xmin = std::min(xmin, x[i]); xmax = std::max(xmax, x[i]);
    ymin = std::min(ymin, y[i]); ymax = std::max(ymax, y[i]);
    rmax = std::max(rmax, R[i]);
  }
  if (!(rmax > 0.0) || !std::isfinite(xmax - xmin) || !std::isfinite(ymax - ymin))
    throw std::runtime_error("neighbour search: non-finite positions or non-positive radii");
  // Cell size = support diameter, enlarged if the box would need far more cells than particles.
  double h = 2.0 * rmax + skin;
  while ((std::floor((xmax - xmin) / h) + 1) * (std::floor((ymax - ymin) / h) + 1) > 4.0 * n + 16) h *= 2.0;
  const int nx = static_cast<int>((xmax - xmin) / h) + 1, ny = static_cast<int>((ymax - ymin) / h) + 1;
  std::vector<int> cell_of(n), start(static_cast<size_t>(nx) * ny + 1, 0), members(n);
  for (int i = 0; i < n; ++i) {
    const int cx = std::min(nx - 1, static_cast<int>((x[i] - xmin) / h));
    const int cy = std::min(ny - 1, static_cast<int>((y[i] - ymin) / h));
    cell_of[i] = cy * nx + cx;
    ++start[cell_of[i] + 1];
  }
  for (size_t c = 0; c + 1 < start.size(); ++c) start[c + 1] += start[c];
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int i = 0; i < n; ++i) members[fill[cell_of[i]]++] = i;  // counting sort: deterministic
  }
  fill_csr(n, [&](int i, auto&& emit) {
    const int cx = cell_of[i] % nx, cy = cell_of[i] / nx;
    for (int qy = std::max(0, cy - 1); qy <= std::min(ny - 1, cy + 1); ++qy)
      for (int qx = std::max(0, cx - 1); qx <= std::min(nx - 1, cx + 1); ++qx) {
        const int c = qy * nx + qx;
        for (int m = start[c]; m < start[c + 1]; ++m) {
          const int j = members[m];
          if (j != i && near(x, y, R, i, j, skin)) emit(j);
        }
      }
  }, out);
}

}  // namespace fvpm
