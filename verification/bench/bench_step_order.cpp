// Whole steps of the square drop with its particles renumbered, to tell whether the growth of the
// cost per particle-step with N comes from the order of the particles in memory (the latency of
// the gathers through the neighbour index) or from the size of the per-slot arrays.
//   BM_StepOrder: L/dx, threads, order (0: the lattice's rows, 1: Morton (Z) order of the lattice
//                 cells, 2: strips 16 columns wide, rows within a strip).
// The physics is the same in every order; only the numbering, and so the memory layout, changes.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <utility>

#include "drop_steps.hpp"
#include "fvpm/setup.hpp"
#include "thread_count.hpp"

using namespace fvpm;

namespace {

enum Order { rows = 0, morton = 1, strips = 2 };
constexpr unsigned strip_width = 16;

std::uint64_t interleave(unsigned ix, unsigned iy) {
  std::uint64_t k = 0;
  for (unsigned b = 0; b < 32; ++b)
    k |= (std::uint64_t{(ix >> b) & 1u} << (2 * b)) | (std::uint64_t{(iy >> b) & 1u} << (2 * b + 1));
  return k;
}

// Key of a lattice site (ix, iy) in the given order.
std::uint64_t order_key(Order o, unsigned ix, unsigned iy) {
  if (o == morton) return interleave(ix, iy);
  if (o == strips) return (std::uint64_t{ix / strip_width} << 42) | (std::uint64_t{iy} << 21) | ix;
  return (std::uint64_t{iy} << 21) | ix;
}

// Renumbers the particles of a uniform lattice of spacing dx in order o.
void renumber(ParticleState& s, double dx, Order o) {
  const int n = s.size();
  const double x0 = *std::min_element(s.x.begin(), s.x.end());
  const double y0 = *std::min_element(s.y.begin(), s.y.end());
  std::vector<std::uint64_t> key(n);
  for (int i = 0; i < n; ++i)
    key[i] = order_key(o, static_cast<unsigned>(std::lround((s.x[i] - x0) / dx)),
                       static_cast<unsigned>(std::lround((s.y[i] - y0) / dx)));
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  std::sort(perm.begin(), perm.end(), [&](int a, int b) { return key[a] < key[b]; });
  const ParticleState old = s;
  for (int i = 0; i < n; ++i) s.copy_particle(i, old, perm[i]);
}

void BM_StepOrder(benchmark::State& state) {
  const fvpm::bench::ThreadCount threads(static_cast<int>(state.range(1)));
  Scene scene;
  scene.drop.L_over_dx = static_cast<int>(state.range(0));
  PhysicsConfig cfg;
  cfg.surface_tension.sigma = 1.0;
  ParticleState s = make_drop_lattice(scene);
  renumber(s, scene.drop.L / scene.drop.L_over_dx, static_cast<Order>(state.range(2)));
  fvpm::bench::time_drop_steps(state, std::move(s), cfg);  // as BM_Step
}

}  // namespace

BENCHMARK(BM_StepOrder)
    ->ArgNames({"L_over_dx", "threads", "order"})
    ->ArgsProduct({{100, 316}, {1, 2}, {rows, morton, strips}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
