// beta_closure: the exact top-hat geometry (docs/method.md 3.1-3.9) against independent references.
//
// Clouds: square and hexagonal lattices clipped to a disc, a square and an annulus, exact and
// jittered by up to 40 % of the spacing, and random clouds with unequal radii (fixed seeds); each
// with no solid, a planar wall, a solid disc, and both (particles whose centre is in a solid are
// removed); R/dx = 1.0 and 1.5. For every cloud the solver's geometry (build_neighbours +
// compute_geometry) is checked for
//   * closure  sum_j beta_ij + sum_b beta_ib + E_i = 0 (docs/method.md 3.4) and exact antisymmetry;
//   * sum_i V_i = |Omega| from an independent boundary integral over the outline of Omega
//     (harness/reference_geometry), itself cross-checked by a row quadrature;
//   * the free-surface set and E_i against an independent brute-force exposed-arc test, and on
//     exact lattices with R = dx against a combinatorial outer-ring rule on lattice indices;
//   * invariance of V_i, |E_i|, |beta_ij| under a translation and a rotation.
// gamma_ij itself is checked against direct GSL quadrature of its defining integral with a
// smoothed kernel of width eps, which must converge to the arc formula at order ~1 (docs/method.md 3.2).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/core.h>
#include <gsl/gsl_fit.h>

#include "fvpm/geometry.hpp"
#include "fvpm/neighbours.hpp"
#include "harness/case.hpp"
#include "harness/clouds.hpp"
#include "harness/reference_geometry.hpp"
#include "harness/table.hpp"

namespace {

using namespace fvpm;
using namespace fvpm::verify;

constexpr double pi = 3.141592653589793;

struct Config {
  std::string name;
  Cloud cloud;
  Solids solids;
  double dx = 0.0;
  bool exact_lattice = false;  // unperturbed lattice (tangent pairs at d = 2R exist)
  Lattice lattice = Lattice::square;
  double R_over_dx = 1.0;
  double y_anchor = 0.0;  // row-quadrature anchor (the wall line if there is one)
};

struct Solve {
  NeighbourList nbr;
  Geometry g;
};

Solve solve(const Cloud& c, const Solids& s) {
  Solve r;
  build_neighbours(c.x, c.y, c.R, r.nbr);
  compute_geometry(c.x, c.y, c.R, s, r.nbr, r.g);
  return r;
}

// Solids scaled with the region: a horizontal wall cutting off the bottom, a disc straddling the
// upper-right edge (so exposed arcs end on both: contact points).
Solids make_solids(const Region& reg, bool wall, bool disc) {
  Solids s;
  if (wall) {
    Wall w;
    w.point = reg.centre + Vec2(0.0, -0.64 * reg.outer);
    w.normal = Vec2(0.0, 1.0);
    s.walls.push_back(w);
  }
  if (disc) {
    Disc d;
    d.centre = reg.centre + reg.outer * Vec2(0.5, 0.62);
    d.radius = 0.3 * reg.outer;
    s.discs.push_back(d);
  }
  return s;
}

std::vector<Config> make_configs(bool quick) {
  const double dx = 0.01;                 // [m]
  const Vec2 c0(0.05, 0.02);              // region centre [m]
  const double size = quick ? 4.6 : 8.3;  // outer radius / half side [dx]
  std::vector<std::pair<std::string, Region>> regions = {
      {"disc", Region::disc(c0, size * dx)},
      {"square", Region::square(c0, 0.8 * size * dx)},
      {"annulus", Region::annulus(c0, 0.45 * size * dx, size * dx)}};
  const std::vector<std::pair<bool, bool>> solid_sets =
      quick ? std::vector<std::pair<bool, bool>>{{false, false}, {true, true}}
            : std::vector<std::pair<bool, bool>>{{false, false}, {true, false}, {false, true}, {true, true}};
  std::vector<Config> out;
  std::uint64_t seed = 20240601;
  for (const auto& [rname, reg] : regions)
    for (Lattice lat : {Lattice::square, Lattice::hexagonal})
      for (double jit : {0.0, 0.4})
        for (double Rdx : {1.0, 1.5})
          for (const auto& [wall, disc] : solid_sets) {
            Config c;
            c.dx = dx;
            c.lattice = lat;
            c.R_over_dx = Rdx;
            c.exact_lattice = jit == 0.0;
            c.cloud = lattice_cloud(lat, dx, reg, Rdx);
            if (jit > 0.0) jitter(c.cloud, dx, jit, ++seed);
            c.solids = make_solids(reg, wall, disc);
            remove_inside(c.cloud, c.solids);
            c.y_anchor = wall ? c.solids.walls[0].point.y() : c0.y();
            c.name = fmt::format("{}_{}_{}_R{}{}{}", lat == Lattice::square ? "sq" : "hex", rname,
                                 jit > 0.0 ? "jit" : "exact", Rdx, wall ? "_wall" : "", disc ? "_disc" : "");
            out.push_back(std::move(c));
          }
  // random clouds with unequal radii (R = R/dx dx (1 +- 0.3))
  const int n_random = quick ? 60 : 220;
  const std::vector<std::uint64_t> seeds = quick ? std::vector<std::uint64_t>{7} : std::vector<std::uint64_t>{7, 11, 13};
  const Region reg = Region::disc(c0, size * dx);
  for (std::uint64_t sd : seeds)
    for (double Rdx : {1.0, 1.5})
      for (const auto& [wall, disc] : solid_sets) {
        Config c;
        c.dx = dx;
        c.R_over_dx = Rdx;
        c.cloud = random_cloud(n_random, reg, dx, Rdx, 0.3, sd);
        c.solids = make_solids(reg, wall, disc);
        remove_inside(c.cloud, c.solids);
        c.y_anchor = wall ? c.solids.walls[0].point.y() : c0.y();
        c.name = fmt::format("random{}_R{}{}{}", sd, Rdx, wall ? "_wall" : "", disc ? "_disc" : "");
        out.push_back(std::move(c));
      }
  return out;
}

// Outer ring of an exact lattice with R = dx, from lattice indices only. Every neighbour's covered
// arc of circle i is a union of whole 30-degree sectors (square: axis neighbours at distance dx
// cover +-60 deg about their direction, diagonal neighbours at sqrt(2) dx cover +-45 deg;
// hexagonal: neighbours at dx cover +-60 deg, second neighbours at sqrt(3) dx cover +-30 deg;
// sites at 2 dx are tangent and cover nothing), so circle i has an exposed arc iff a sector is
// uncovered:
//   square:     some axis site is empty together with one of its two flanking diagonal sites;
//   hexagonal:  two adjacent nearest-neighbour sites and the second-neighbour site between them
//               are all empty.
std::vector<std::uint8_t> lattice_ring(const Cloud& c, Lattice lat) {
  std::set<std::pair<int, int>> present;
  for (int k = 0; k < c.size(); ++k) present.insert({c.li[k], c.lj[k]});
  std::vector<std::uint8_t> ring(c.size(), 0);
  for (int k = 0; k < c.size(); ++k) {
    auto has = [&](std::pair<int, int> d) { return present.count({c.li[k] + d.first, c.lj[k] + d.second}) > 0; };
    if (lat == Lattice::square) {
      const std::pair<int, int> A[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
      const std::pair<int, int> D[4] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};  // D[m] between A[m], A[m+1]
      for (int m = 0; m < 4; ++m)
        if (!has(A[m]) && (!has(D[m]) || !has(D[(m + 3) % 4]))) ring[k] = 1;
    } else {
      const std::pair<int, int> nn[6] = {{1, 0}, {0, 1}, {-1, 1}, {-1, 0}, {0, -1}, {1, -1}};
      const std::pair<int, int> sn[6] = {{1, 1}, {-1, 2}, {-2, 1}, {-1, -1}, {1, -2}, {2, -1}};
      for (int m = 0; m < 6; ++m)
        if (!has(nn[m]) && !has(nn[(m + 1) % 6]) && !has(sn[m])) ring[k] = 1;
    }
  }
  return ring;
}

struct Invariance {
  double V = 0, E = 0, beta = 0;
};

// Max relative differences between two solves of the same particles (moved rigidly):
// |dV_i| / V_i, | |E_i| - |E_i'| | / R_i, | |beta_ij| - |beta_ij'| | / R_i (missing pair: |beta| = 0).
Invariance compare(const Cloud& c, const Solve& a, const Solve& b) {
  Invariance r;
  for (int i = 0; i < c.size(); ++i) {
    r.V = std::max(r.V, std::abs(a.g.V[i] - b.g.V[i]) / a.g.V[i]);
    r.E = std::max(r.E, std::abs(a.g.E[i].norm() - b.g.E[i].norm()) / c.R[i]);
    int sa = a.nbr.offset[i], sb = b.nbr.offset[i];
    const int ea = a.nbr.offset[i + 1], eb = b.nbr.offset[i + 1];
    while (sa < ea || sb < eb) {
      const int ja = sa < ea ? a.nbr.index[sa] : INT32_MAX, jb = sb < eb ? b.nbr.index[sb] : INT32_MAX;
      double ba = 0, bb = 0;
      if (ja <= jb) ba = a.g.beta[sa++].norm();
      if (jb <= ja) bb = b.g.beta[sb++].norm();
      r.beta = std::max(r.beta, std::abs(ba - bb) / c.R[i]);
    }
  }
  return r;
}

struct Metrics {
  double closure = 0, antisym = 0, area_bi = 0, area_rows = 0, area_rows_bound = 0, area_rows_ratio = 0;
  int fs_mismatch = 0, arc_count_mismatch = 0, n_free = 0;
  double E_err = 0, E_err_lattice = 0;
  Invariance tr, rot;
  double A = 0, perimeter = 0, sumV = 0, A_rows = 0;
};

// Least-squares slope and intercept of log(err) against log(eps).
std::pair<double, double> fit_loglog(const std::vector<double>& e, const std::vector<double>& err) {
  std::vector<double> lx, ly;
  for (size_t k = 0; k < e.size(); ++k) {
    lx.push_back(std::log(e[k]));
    ly.push_back(std::log(err[k]));
  }
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(lx.data(), 1, ly.data(), 1, lx.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  return {c1, c0};
}

constexpr double h_rows_over_dx = 1e-3;  // row quadrature spacing

// Per-particle closure residuals of one cloud: rows {particle (all clouds), config, residual, plotted}.
struct ClosureRows {
  Rows rows;
  int particle_offset = 0;
};

// Closure and antisymmetry of one solve (docs/method.md 3.4).
void measure_closure(const Cloud& c, const Solve& s, int config_index, Metrics& m, ClosureRows& out) {
  const Geometry& g = s.g;
  for (int i = 0; i < c.size(); ++i) {
    Vec2 sum = g.E[i];
    for (int q = s.nbr.offset[i]; q < s.nbr.offset[i + 1]; ++q) {
      sum += g.beta[q];
      const Vec2 a = g.beta[q] + g.beta[s.nbr.rev[q]];
      m.antisym = std::max({m.antisym, std::abs(a.x()), std::abs(a.y())});
    }
    for (int f = g.solid_face_offset[i]; f < g.solid_face_offset[i + 1]; ++f) sum += g.solid_faces[f].beta;
    const double res = sum.norm() / c.R[i];
    m.closure = std::max(m.closure, res);
    out.rows.push_back({double(out.particle_offset + i), double(config_index), res, std::max(res, 1e-18)});
  }
  out.particle_offset += c.size();
}

// The free-surface set, arc counts and E_i against the independent exposure test; sum V against the
// boundary integral and the row quadrature, with the row rule's a-priori bound.
void measure_exposure_and_area(const Config& cf, const Solve& s, Metrics& m) {
  const Cloud& c = cf.cloud;
  const Geometry& g = s.g;
  const int n = c.size();
  const ref::Exposure ex = ref::exposed_arcs(c.x, c.y, c.R, cf.solids);
  std::vector<int> n_arcs(n, 0), n_arcs_ref(n, 0);
  for (const auto& a : g.arcs) ++n_arcs[a.i];
  for (const auto& a : ex.arcs) ++n_arcs_ref[a.i];
  for (int i = 0; i < n; ++i) {
    if (g.free_surface[i] != ex.exposed[i]) ++m.fs_mismatch;
    if (n_arcs[i] != n_arcs_ref[i]) ++m.arc_count_mismatch;
    double& E_err = cf.exact_lattice ? m.E_err_lattice : m.E_err;
    E_err = std::max(E_err, (g.E[i] - ex.E[i]).norm() / c.R[i]);
    m.n_free += g.free_surface[i];
  }
  const ref::Area A = ref::fluid_area_boundary(c.x, c.y, c.R, cf.solids, ex);
  m.A = A.area;
  m.perimeter = A.perimeter();
  for (int i = 0; i < n; ++i) m.sumV += g.V[i];
  m.area_bi = std::abs(m.sumV - A.area) / A.area;
  const double h = h_rows_over_dx * cf.dx;
  m.A_rows = ref::fluid_area_rows(c.x, c.y, c.R, cf.solids, h, cf.y_anchor);
  m.area_rows = std::abs(m.A_rows - A.area) / A.area;
  // A priori bound of the row rule: the row length has a sqrt singularity at every top/bottom
  // point of the outline (<= 2 per exposed arc, 2 per body circle); the midpoint rule errs there
  // by <= 2 sqrt(2 r) |zeta(-1/2)| h^1.5 = 0.59 sqrt(r) h^1.5 each; a factor 2 covers the O(h^2) kinks.
  double b = 0;
  for (const auto& a : ex.arcs) b += 2.0 * 0.59 * std::sqrt(c.R[a.i]) * std::pow(h, 1.5);
  for (const Disc& d : cf.solids.discs) b += 2.0 * 0.59 * std::sqrt(d.radius) * std::pow(h, 1.5);
  m.area_rows_bound = 2.0 * b / A.area;
  m.area_rows_ratio = m.area_rows / m.area_rows_bound;
}

// The free-surface set of an exact lattice with R = dx and no solids against the outer-ring rule.
struct RingCheck {
  int count = 0, mismatch = 0;
};
void check_ring(const Config& cf, const Solve& s, RingCheck& ring) {
  if (!cf.exact_lattice || cf.R_over_dx != 1.0 || !cf.solids.empty()) return;
  const auto on_ring = lattice_ring(cf.cloud, cf.lattice);
  for (int i = 0; i < cf.cloud.size(); ++i) {
    ring.count += on_ring[i];
    if (on_ring[i] != s.g.free_surface[i]) ++ring.mismatch;
  }
}

// Every check of one cloud.
Metrics measure(const Config& cf, int config_index, ClosureRows& closure, RingCheck& ring) {
  const Vec2 shift(0.37, -1.21);  // [m]
  const double angle = 0.3;       // [rad]
  const Cloud& c = cf.cloud;
  const Solve s = solve(c, cf.solids);
  Metrics m;
  measure_closure(c, s, config_index, m, closure);
  measure_exposure_and_area(cf, s, m);
  check_ring(cf, s, ring);
  const Solve st = solve(moved(c, 0.0, shift), moved(cf.solids, 0.0, shift));
  const Solve sr = solve(moved(c, angle, Vec2(0, 0)), moved(cf.solids, angle, Vec2(0, 0)));
  m.tr = compare(c, s, st);
  m.rot = compare(c, s, sr);
  return m;
}

// The worst of every cloud: invariance on exact lattices has its own gate (tangent pairs, see toml).
void merge(Metrics& all, double& lattice_inv_max, const Config& cf, const Metrics& m) {
  if (cf.exact_lattice) {
    lattice_inv_max = std::max({lattice_inv_max, m.tr.V, m.tr.E, m.tr.beta, m.rot.V, m.rot.E, m.rot.beta});
  } else {
    for (auto [a, b] : {std::pair{&all.tr, &m.tr}, std::pair{&all.rot, &m.rot}}) {
      a->V = std::max(a->V, b->V);
      a->E = std::max(a->E, b->E);
      a->beta = std::max(a->beta, b->beta);
    }
  }
  all.closure = std::max(all.closure, m.closure);
  all.antisym = std::max(all.antisym, m.antisym);
  all.area_bi = std::max(all.area_bi, m.area_bi);
  all.area_rows = std::max(all.area_rows, m.area_rows);
  all.area_rows_bound = std::max(all.area_rows_bound, m.area_rows_bound);
  all.area_rows_ratio = std::max(all.area_rows_ratio, m.area_rows_ratio);
  all.E_err_lattice = std::max(all.E_err_lattice, m.E_err_lattice);
  all.fs_mismatch += m.fs_mismatch;
  all.arc_count_mismatch += m.arc_count_mismatch;
  all.E_err = std::max(all.E_err, m.E_err);
}

// gamma_ij against direct quadrature of the smoothed-kernel integral: 7 discs of unequal radii
// (R in [0.75, 1.25] m), free space and (full tier) with a wall cutting the supports.
struct GammaStudy {
  std::vector<double> eps, err_free, err_wall, err_max;  // per eps: the largest |gamma error| [m]
  int gsl_status = 0, n_pairs = 0;
  double gamma_scale = 0.0;  // largest |gamma_ij|
  double order = NAN, log_c = NAN;  // fitted err ~ c eps^order
};

GammaStudy gamma_study(bool quick) {
  GammaStudy gs;
  const Cloud gc = random_cloud(7, Region::disc(Vec2(0.3, -0.2), 0.9), 1.0, 1.0, 0.25, 99);
  Solids gwall;
  Wall w;
  w.point = Vec2(0.0, *std::min_element(gc.y.begin(), gc.y.end()) - 0.35);
  w.normal = Vec2(0.0, 1.0);
  gwall.walls.push_back(w);
  gs.eps = quick ? std::vector<double>{0.016, 0.008, 0.004, 0.002} : std::vector<double>{0.064, 0.032, 0.016, 0.008, 0.004, 0.002};
  gs.err_free.assign(gs.eps.size(), 0.0);
  gs.err_wall.assign(gs.eps.size(), 0.0);
  gs.err_max.assign(gs.eps.size(), 0.0);
  for (int with_wall = 0; with_wall < (quick ? 1 : 2); ++with_wall) {  // quick tier: free space only
    const Solids& sol = with_wall ? gwall : Solids{};
    const Solve s = solve(gc, sol);
    for (int i = 0; i < gc.size(); ++i)
      for (int q = s.nbr.offset[i]; q < s.nbr.offset[i + 1]; ++q) {
        const int j = s.nbr.index[q];
        const Vec2 exact = s.g.gamma_ij[q];
        gs.gamma_scale = std::max(gs.gamma_scale, exact.norm());
        ++gs.n_pairs;
        for (size_t e = 0; e < gs.eps.size(); ++e) {
          const ref::GammaQuad gq = ref::gamma_smoothed(gc.x, gc.y, gc.R, sol, i, j, gs.eps[e]);
          if (gq.status != 0) gs.gsl_status = gq.status;
          const double err = (gq.gamma - exact).norm();
          double& worst = (with_wall ? gs.err_wall : gs.err_free)[e];
          worst = std::max(worst, err);
          gs.err_max[e] = std::max(gs.err_max[e], err);
        }
      }
  }
  std::tie(gs.order, gs.log_c) = fit_loglog(gs.eps, gs.err_max);
  return gs;
}

// The particles, exposed arcs and solids of one cloud, for the report's picture.
void write_cloud_plot(const std::filesystem::path& dir, const Config& cf, const std::string& tier) {
  const Cloud& c = cf.cloud;
  const Solve s = solve(c, cf.solids);
  Rows parts;
  for (int i = 0; i < c.size(); ++i) parts.push_back({c.x[i], c.y[i], c.R[i], double(s.g.free_surface[i])});
  write_table(dir / "cloud_particles.dat", {"x_m", "y_m", "R_m", "free_surface"}, parts,
              {"cloud " + cf.name + ": particle centres, support radii, free-surface flag", tier});
  std::vector<Rows> arcs;
  for (const ExposedArc& a : s.g.arcs) {
    Rows r;
    const int np = 2 + static_cast<int>(std::ceil((a.theta_b - a.theta_a) / (2.0 * pi) * 90.0));
    for (int k = 0; k <= np; ++k) {
      const double t = a.theta_a + (a.theta_b - a.theta_a) * k / np;
      r.push_back({c.x[a.i] + c.R[a.i] * std::cos(t), c.y[a.i] + c.R[a.i] * std::sin(t), double(a.i)});
    }
    arcs.push_back(r);
  }
  write_blocks(dir / "cloud_arcs.dat", {"x_m", "y_m", "particle"}, arcs,
               {"exposed arcs (Geometry::arcs, theta_a..theta_b) sampled, one block per arc"});
  Rows wall, disc;
  double xlo = 1e300, xhi = -1e300;
  for (int i = 0; i < c.size(); ++i) {
    xlo = std::min(xlo, c.x[i] - 2 * c.R[i]);
    xhi = std::max(xhi, c.x[i] + 2 * c.R[i]);
  }
  for (const Wall& w : cf.solids.walls) {
    const Vec2 t(-w.normal.y(), w.normal.x());
    for (double tau : {xlo - w.point.x(), xhi - w.point.x()}) wall.push_back({(w.point + tau * t).x(), (w.point + tau * t).y()});
  }
  for (const Disc& d : cf.solids.discs)
    for (int k = 0; k <= 180; ++k)
      disc.push_back({d.centre.x() + d.radius * std::cos(2 * pi * k / 180), d.centre.y() + d.radius * std::sin(2 * pi * k / 180)});
  write_blocks(dir / "cloud_solids.dat", {"x_m", "y_m"}, {wall, disc}, {"wall line and body outline"}, {"wall", "disc"});
}

void write_gamma(const std::filesystem::path& dir, const GammaStudy& gs, bool quick, const std::string& tier) {
  Rows r;
  for (size_t e = 0; e < gs.eps.size(); ++e)
    r.push_back({gs.eps[e], gs.err_max[e], gs.err_free[e], quick ? std::nan("") : gs.err_wall[e],
                 std::exp(gs.log_c) * std::pow(gs.eps[e], gs.order)});
  write_table(dir / "gamma_convergence.dat", {"eps_m", "err_max_m", "err_free_m", "err_wall_m", "fit_m"}, r,
              {"max over pairs |gamma_ij(quadrature, eps) - gamma_ij(arc formula)|, 7 discs R in [0.75,1.25] m",
               fmt::format("pairs = {}, max |gamma_ij| = {:.6g} m, GSL status = {}", gs.n_pairs, gs.gamma_scale, gs.gsl_status),
               fmt::format("fitted order = {:.6g}, constant = {:.6g}", gs.order, std::exp(gs.log_c)), tier});
}

void print_log(std::size_t n_configs, int particles, const RingCheck& ring, const Metrics& all, double lattice_inv_max,
               const GammaStudy& gs, bool quick) {
  fmt::print("beta_closure: {} clouds, {} particles, {} free-surface particles on lattice rings\n", n_configs, particles,
             ring.count);
  fmt::print("  area: sum V vs boundary integral {:.3g}; rows {:.3g} (max a-priori bound {:.3g}, max ratio {:.3g})\n",
             all.area_bi, all.area_rows, all.area_rows_bound, all.area_rows_ratio);
  fmt::print("  E vs reference: generic {:.3g}, exact lattices {:.3g}; arc count mismatches {}\n", all.E_err,
             all.E_err_lattice, all.arc_count_mismatch);
  fmt::print("  invariance on exact lattices {:.3g} (gate invariance_lattice); gamma: order {:.4g}, err(eps_min) {:.4g} m, status {}\n",
             lattice_inv_max, gs.order, gs.err_max.back(), gs.gsl_status);
  for (size_t e = 0; e < gs.eps.size(); ++e)
    fmt::print("  eps {:.4g}: err free {:.4g} wall {}\n", gs.eps[e], gs.err_free[e],
               quick ? std::string("(full tier only)") : fmt::format("{:.4g}", gs.err_wall[e]));
}

// Every cloud's metrics, merged into the gates' maxima, with the per-cloud and per-particle rows.
struct Survey {
  Metrics all;
  double lattice_inv_max = 0;  // invariance on exact lattices (own gate: tangent pairs, see toml)
  RingCheck ring;
  ClosureRows closure;
  Rows summary;
  int plot_config = -1;
};

Survey survey(const std::vector<Config>& configs) {
  Survey s;
  for (size_t ci = 0; ci < configs.size(); ++ci) {
    const Config& cf = configs[ci];
    const Metrics m = measure(cf, int(ci), s.closure, s.ring);
    merge(s.all, s.lattice_inv_max, cf, m);
    s.summary.push_back({double(ci), double(cf.cloud.size()), double(m.n_free), m.closure, m.antisym, m.area_bi,
                         m.area_rows, double(m.fs_mismatch), double(m.arc_count_mismatch), std::max(m.E_err, m.E_err_lattice),
                         m.tr.V, m.tr.E, m.tr.beta, m.rot.V, m.rot.E, m.rot.beta, m.A, m.perimeter, m.area_rows_bound});
    if (cf.name == "sq_disc_jit_R1_wall_disc") s.plot_config = static_cast<int>(ci);
  }
  return s;
}

void write_survey(const std::filesystem::path& dir, const std::vector<Config>& configs, const Survey& s,
                  const std::string& tier) {
  std::vector<std::string> names;
  for (size_t ci = 0; ci < configs.size(); ++ci) names.push_back(fmt::format("config {} = {}", ci, configs[ci].name));
  names.insert(names.begin(), {"beta_closure: per-cloud metrics", tier,
                               "closure = max_i |sum_j beta_ij + sum_b beta_ib + E_i| / R_i; inv_* = max relative differences",
                               fmt::format("row quadrature spacing h = {} dx", h_rows_over_dx)});
  write_table(dir / "summary.dat",
              {"config", "N", "n_free", "closure", "antisym", "area_bi_rel", "area_rows_rel", "fs_mismatch",
               "arc_count_mismatch", "E_err", "tr_V", "tr_E", "tr_beta", "rot_V", "rot_E", "rot_beta", "area_m2",
               "perimeter_m", "area_rows_bound"},
              s.summary, names);
  write_table(dir / "closure.dat", {"particle", "config", "residual", "residual_plot"}, s.closure.rows,
              {"closure residual |sum_j beta_ij + sum_b beta_ib + E_i| / R_i per particle, all clouds", tier,
               "residual_plot = max(residual, 1e-18) so exact zeros show on a log axis"});
  if (s.plot_config >= 0) write_cloud_plot(dir, configs[s.plot_config], tier);
}

void gate_survey(CaseContext& ctx, const Survey& s, const GammaStudy& gs) {
  const Metrics& all = s.all;
  ctx.gate("closure_residual", all.closure);
  ctx.gate("antisymmetry", all.antisym);
  ctx.gate("volume_sum_vs_boundary", all.area_bi);
  ctx.gate("area_rows_err_over_bound", all.area_rows_ratio);
  ctx.gate("free_surface_mismatches", all.fs_mismatch);
  ctx.gate("exposed_arc_count_mismatch", all.arc_count_mismatch);
  ctx.gate("exposed_vector_vs_ref", all.E_err);
  ctx.gate("exposed_vector_lattice", all.E_err_lattice);
  ctx.gate("lattice_ring_mismatches", s.ring.count > 0 ? s.ring.mismatch : std::nan(""));
  ctx.gate("translation_V", all.tr.V);
  ctx.gate("translation_E", all.tr.E);
  ctx.gate("translation_beta", all.tr.beta);
  ctx.gate("rotation_V", all.rot.V);
  ctx.gate("rotation_E", all.rot.E);
  ctx.gate("rotation_beta", all.rot.beta);
  ctx.gate("invariance_lattice", s.lattice_inv_max);
  ctx.gate("gamma_quad_status", gs.gsl_status);
  ctx.gate("gamma_err_smallest_eps", gs.err_max.back());
  ctx.gate("gamma_observed_order", gs.order);
}

}  // namespace

FVPM_CASE(beta_closure, "exact top-hat geometry: closure, volumes, free surface, gamma vs quadrature") {
  const bool quick = ctx.quick();
  const std::vector<Config> configs = make_configs(quick);
  const Survey s = survey(configs);
  const GammaStudy gs = gamma_study(quick);
  const std::string tier = std::string("tier: ") + (quick ? "quick" : "full");
  write_survey(ctx.data_dir(), configs, s, tier);  // the data files before the gates
  write_gamma(ctx.data_dir(), gs, quick, tier);
  print_log(configs.size(), s.closure.particle_offset, s.ring, s.all, s.lattice_inv_max, gs, quick);
  gate_survey(ctx, s, gs);
}
