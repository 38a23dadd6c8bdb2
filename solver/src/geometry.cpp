// Exact top-hat FVPM geometry (docs/method.md sections 3.2-3.8). Kernel weights are 1, so a sub-arc of
// circle k covered by n other supports has kernel sums n outside and n + 1 inside: its weight in
// gamma and lambda is 1/(n (n + 1)), in the own-boundary term Lambda 1/(n + 1).
#include "fvpm/geometry.hpp"
#include "fvpm/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <omp.h>

#include "circle_sweep.hpp"

namespace fvpm {
namespace {

using detail::CircleSweep;
using detail::Interval;

// Relative tolerance for "same centre" and internal tangency decisions.
constexpr double same_point_tol = 1e-12;

std::string where(int i, double x, double y) {
  return "particle " + std::to_string(i) + " at (" + std::to_string(x) + ", " + std::to_string(y) + ")";
}

void check_centres_in_fluid(const std::vector<double>& x, const std::vector<double>& y,
                            const Solids& solids) {
  const CentreInSolid c = first_centre_in_solid(solids, x, y);
  if (c.solid >= 0)
    throw GeometryError(where(c.particle, x[c.particle], y[c.particle]) + " is inside solid " + std::to_string(c.solid));
}

void check_solids_apart(const Solids& solids) {
  for (size_t i = 0; i < solids.discs.size(); ++i)
    for (const Wall& w : solids.walls) {
      const Disc& d = solids.discs[i];
      if ((d.centre - w.point).dot(w.normal) < d.radius)
        throw GeometryError("disc " + std::to_string(i) + " overlaps a wall; solids must not touch");
    }
  for (size_t i = 0; i < solids.discs.size(); ++i)
    for (size_t k = i + 1; k < solids.discs.size(); ++k) {
      const Disc &a = solids.discs[i], &b = solids.discs[k];
      if ((a.centre - b.centre).norm() < a.radius + b.radius)
        throw GeometryError("discs " + std::to_string(i) + " and " + std::to_string(k) + " overlap");
    }
}

// Half of the circle centred on direction e (unit vector).
void set_half_circle(Interval& I, const Vec2& e) {
  I.ua = Vec2(e.y(), -e.x());
  I.ub = Vec2(-e.y(), e.x());
  I.a = detail::angle_of(I.ua);
  I.b = detail::angle_of(I.ub);
  I.full = false;
}

// Solid intervals that exclude part of circle (c, Rc) from the fluid domain.
void add_solid_intervals(const Solids& solids, const Vec2& c, double Rc, CircleSweep& sw) {
  for (int b = 0; b < solids.count(); ++b) {
    Interval I;
    I.excluded = true;
    if (const Wall* wall = solids.wall_at(b)) {
      const Wall& w = *wall;
      const double s = (c - w.point).dot(w.normal);
      if (s >= Rc) continue;
      const double cd = s / Rc;
      const Vec2 e = -w.normal;  // centre of the excluded arc
      if (!detail::set_cut_interval(I, e, cd, detail::angle_of(e), std::acos(cd))) continue;
    } else {
      const Disc& D = *solids.disc_at(b);
      const double d = (D.centre - c).norm();
      if (d >= Rc + D.radius || d + D.radius <= Rc) continue;  // apart, or body wholly inside S
      if (!detail::set_cover_interval(I, c, Rc, D.centre, D.radius, d)) continue;
    }
    I.ua.normalize();  // keep |u| = 1 to round-off for the arc normals
    I.ub.normalize();
    I.tag = -1 - b;  // solid code, reported as the end of an exposed arc
    sw.iv.push_back(I);
  }
}

struct SolidContribution {
  std::vector<SolidFace> faces;
  std::vector<double> V;  // per particle: volume terms from solid surfaces
};

// Wall line sweep (docs/method.md 3.6): chords of the supports on the wall, split where they overlap.
void sweep_wall(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& R,
                const Solids& solids, int b, SolidContribution& out) {
  const Wall& w = solids.walls[b];
  const Vec2 t(-w.normal.y(), w.normal.x());
  // The part of the wall line not inside another wall: tau in [lo, hi].
  double lo = -INFINITY, hi = INFINITY;
  for (int o = 0; o < static_cast<int>(solids.walls.size()); ++o) {
    if (o == b) continue;
    const Wall& v = solids.walls[o];
    const double f0 = (w.point - v.point).dot(v.normal), f1 = t.dot(v.normal);
    if (f1 == 0.0) { if (f0 <= 0.0) return; continue; }
    const double tau0 = -f0 / f1;
    if (f1 > 0.0) lo = std::max(lo, tau0); else hi = std::min(hi, tau0);
  }
  if (!(lo < hi)) return;
  struct Ev { double tau; int i; int type; };
  std::vector<Ev> ev;
  std::vector<std::pair<double, double>> chord(x.size());
  std::vector<int> touching;
  for (int i = 0; i < static_cast<int>(x.size()); ++i) {
    const Vec2 xi(x[i], y[i]);
    const double s = (xi - w.point).dot(w.normal);
    if (s >= R[i]) continue;
    const double c = std::sqrt(R[i] * R[i] - s * s), tc = (xi - w.point).dot(t);
    const double a = std::max(lo, tc - c), e = std::min(hi, tc + c);
    if (!(a < e)) continue;
    touching.push_back(i);
    ev.push_back({a, i, +1});
    ev.push_back({e, i, -1});
  }
  std::sort(ev.begin(), ev.end(), [](const Ev& p, const Ev& q) {
    if (p.tau != q.tau) return p.tau < q.tau;
    if (p.type != q.type) return p.type > q.type;
    return p.i < q.i;
  });
  std::vector<double> P_start(x.size(), 0.0), P_end(x.size(), 0.0);
  double P = 0, t_prev = 0;
  int n = 0;
  for (const Ev& e : ev) {
    if (n > 0) P += (e.tau - t_prev) / n;
    (e.type > 0 ? P_start : P_end)[e.i] = P;
    n += e.type;
    t_prev = e.tau;
  }
  const Vec2 n_b = -w.normal;  // outward normal of the fluid
  for (int i : touching) {
    const double L = P_end[i] - P_start[i];  // int psi_i ds along the wall
    if (!(L > 0.0)) continue;
    const Vec2 xi(x[i], y[i]);
    const double s = (xi - w.point).dot(w.normal);
    out.faces.push_back({i, b, L * n_b, xi - s * w.normal, s});
    out.V[i] += 0.5 * s * L;
  }
}

// Body circle sweep: arcs of the disc surface inside the supports, split where they overlap.
void sweep_disc(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& R,
                const Solids& solids, int b, SolidContribution& out) {
  const Disc& D = *solids.disc_at(b);
  CircleSweep sw;
  std::vector<int> owner;
  for (int i = 0; i < static_cast<int>(x.size()); ++i) {
    const Vec2 xi(x[i], y[i]);
    const double d = (xi - D.centre).norm();
    if (d >= R[i] + D.radius) continue;
    Interval I;
    if (d + D.radius <= R[i]) I.full = true;
    else if (!detail::set_cover_interval(I, D.centre, D.radius, xi, R[i], d)) continue;
    sw.iv.push_back(I);
    owner.push_back(i);
  }
  sw.run(D.radius, [](int n) { return 1.0 / n; }, [](int) { return 0.0; }, false);
  for (size_t k = 0; k < owner.size(); ++k) {
    const int i = owner[k];
    const Interval& I = sw.iv[k];
    if (!(I.dL > 0.0)) continue;
    const Vec2 xi(x[i], y[i]);
    const Vec2 e = (xi - D.centre).normalized();
    out.faces.push_back({i, b, -I.dN, D.centre + D.radius * e, (xi - D.centre).norm() - D.radius});
    out.V[i] += -0.5 * (D.radius * I.dL + (D.centre - xi).dot(I.dN));
  }
}

// How the support of j covers the circle of k (docs/method.md 3.7 step 2), d = |x_j - x_k|.
enum class Cover {
  same_circle,  // coincident circles: resolved as a vanishing offset by index
  whole,        // S_j contains circle k
  nothing,      // S_j lies inside S_k
  arc,          // circle k is cut: an arc [theta - delta, theta + delta] lies inside S_j
};

Cover cover_of(double d, double Rk, double Rj) {
  const double tol = same_point_tol * std::max(Rk, Rj);
  if (d <= tol && std::abs(Rk - Rj) <= tol) return Cover::same_circle;
  if (d + Rk <= Rj + tol) return Cover::whole;
  if (d + Rj <= Rk + tol) return Cover::nothing;
  return Cover::arc;
}

// How S_j covers circle k in the sweep of k, for slot (k -> j): whether it adds an interval, and
// its ends (vectors and angles), with the same arithmetic as a sweep that computed them itself.
struct SlotCover {
  enum Kind : std::uint8_t { none, cut, full };  // none: a skin pair, S_j inside S_k, or an empty cut
  Kind kind = none;
  Vec2 ua{0, 0}, ub{0, 0};  // cut only
  double a = 0, b = 0;      // cut only
};

SlotCover slot_cover_of(const Interval& I, bool kept) {
  SlotCover c;
  if (!kept) return c;
  c.kind = I.full ? SlotCover::full : SlotCover::cut;
  if (I.full) return c;  // the sweep reads no end of a full interval
  c.ua = I.ua;
  c.ub = I.ub;
  c.a = I.a;
  c.b = I.b;
  return c;
}

// Interval of slot (k -> j) for circle (c, Rk) and the other support (xj, Rj), d = |xj - c|,
// cover its classification, cd its cover_cos (Cover::arc only), theta and delta its end angles.
SlotCover one_slot_cover(int k, int j, const Vec2& c, const Vec2& xj, double d, Cover cover, double cd,
                         double theta, double delta) {
  Interval I;
  bool kept = true;
  if (cover == Cover::nothing) kept = false;
  // Same circle twice: take the limit of a vanishing offset along +x for the higher index,
  // where each covers the half of the other's circle facing it.
  else if (cover == Cover::same_circle) set_half_circle(I, j > k ? Vec2(1, 0) : Vec2(-1, 0));
  else if (cover == Cover::whole) I.full = true;
  else kept = detail::set_cut_interval(I, (xj - c) / d, cd, theta, delta);
  return slot_cover_of(I, kept);
}

// Fills the SlotCover of both slots of every pair (i, j > i) of particle i, so that the work shared
// by a pair is done once. Seen from x_j the direction is theta + pi and, for equal radii, the
// half-angle is the same: one atan2 and one acos per pair instead of two atan2 per slot; and
// x_i - x_j = -(x_j - x_i) exactly, so the end vectors of j's interval are exact negatives of
// i's (rotations of -e by the same cos and sin). Each slot is written by the lower index of its
// pair only, so the table is the same for any thread count.
void pair_slot_covers(int i, const std::vector<double>& x, const std::vector<double>& y,
                      const std::vector<double>& R, const NeighbourList& nbr, std::vector<SlotCover>& out) {
  const Vec2 xi(x[i], y[i]);
  for (int s = nbr.offset[i]; s < nbr.offset[i + 1]; ++s) {
    const int j = nbr.index[s];
    if (j < i) continue;
    const int r = nbr.rev[s];
    if (!supports_overlap(x[j] - xi.x(), y[j] - xi.y(), R[i], R[j])) {  // skin pair
      out[s] = out[r] = SlotCover{};
      continue;
    }
    const Vec2 xj(x[j], y[j]);
    const double d = (xj - xi).norm();
    const Cover cover_i = cover_of(d, R[i], R[j]), cover_j = cover_of(d, R[j], R[i]);
    const bool cut_i = cover_i == Cover::arc, cut_j = cover_j == Cover::arc;
    if (!cut_i && !cut_j) {
      out[s] = one_slot_cover(i, j, xi, xj, d, cover_i, 0, 0, 0);
      out[r] = one_slot_cover(j, i, xj, xi, d, cover_j, 0, 0, 0);
      continue;
    }
    const double theta = detail::angle_of((xj - xi) / d), theta_j = detail::wrap_angle(theta + std::numbers::pi);
    const double cd_i = cut_i ? detail::cover_cos(d, R[i], R[j]) : 0.0;
    const double delta_i = cut_i ? std::acos(cd_i) : 0.0;
    if (cut_i && cut_j && R[i] == R[j]) {
      const Vec2 e = (xj - xi) / d;
      const double sd = detail::sin_of_cos(cd_i);
      const Vec2 ua(e.x() * cd_i + e.y() * sd, e.y() * cd_i - e.x() * sd);  // rotate e by -delta
      const Vec2 ub(e.x() * cd_i - e.y() * sd, e.y() * cd_i + e.x() * sd);  // rotate e by +delta
      Interval I;
      out[s] = slot_cover_of(I, detail::set_cut_ends(I, ua, ub, cd_i, sd, theta, delta_i));
      out[r] = slot_cover_of(I, detail::set_cut_ends(I, -ua, -ub, cd_i, sd, theta_j, delta_i));
      continue;
    }
    const double cd_j = cut_j ? detail::cover_cos(d, R[j], R[i]) : 0.0;
    const double delta_j = cut_j ? std::acos(cd_j) : 0.0;
    out[s] = one_slot_cover(i, j, xi, xj, d, cover_i, cd_i, theta, delta_i);
    out[r] = one_slot_cover(j, i, xj, xi, (xi - xj).norm(), cover_j, cd_j, theta_j, delta_j);
  }
}

// The weights of the sweep's sub-arcs (see the top of this file) for the usual n, looked up
// instead of two divisions per sub-arc: the same expressions, evaluated once.
struct SweepWeights {
  static constexpr int size = 64;
  double cover[size], own[size];  // 1/(n (n + 1)) (n >= 1 only), 1/(n + 1)
  SweepWeights() {
    for (int n = 0; n < size; ++n) {
      cover[n] = 1.0 / (n * (n + 1.0));
      own[n] = 1.0 / (n + 1.0);
    }
  }
};
const SweepWeights sweep_weights;

// What the sweeps write, per slot and per particle, as bare arrays, passed by value: each thread
// writes only its own particles' entries and reads no memory that another thread writes. Reading
// the calling thread's thread_local vector headers on every slot, while that thread rewrote its
// own thread_local scratch in the same cache line, cost a third of the sweep on 2 threads
// (reference/cost.md 9.11).
struct SweepOutput {
  Vec2* gamma_ji;               // per slot: gamma_jk of slot (k -> j), docs/method.md 3.2
  double* lambda;               // per slot: lambda_jk, docs/method.md 3.5
  std::uint8_t* rank;           // per slot, two each: Geometry::sweep_rank
  double* Lambda;               // per particle
  Vec2* E;                      // per particle
  std::uint8_t* free_surface;   // per particle
};

// One thread's scratch of the sweeps: the sweep itself, interval -> slot, the exposed arcs found.
struct SweepScratch {
  CircleSweep sw;
  std::vector<int> slot_of;
  std::vector<ExposedArc> arcs;
};

// Sweep of particle circle k: per-slot gamma_jk and lambda_jk, Lambda_k, E_k and exposed arcs.
void sweep_particle(int k, const std::vector<double>& x, const std::vector<double>& y,
                    const std::vector<double>& R, const Solids& solids, const NeighbourList& nbr,
                    const SlotCover* cover, SweepScratch& scratch, SweepOutput out,
                    const GeometryOptions& opt) {
  const Vec2 c(x[k], y[k]);
  const double Rk = R[k];
  CircleSweep& sw = scratch.sw;
  sw.clear();
  const int s0 = nbr.offset[k], s1 = nbr.offset[k + 1];
  // Interval index -> neighbour slot (or solid) through `slot_of`.
  std::vector<int>& slot_of = scratch.slot_of;
  slot_of.clear();
  for (int s = s0; s < s1; ++s) {
    out.gamma_ji[s] = Vec2(0, 0);
    out.lambda[s] = 0;
    const int rank_a = out.rank[2 * s], rank_b = out.rank[2 * s + 1];
    out.rank[2 * s] = out.rank[2 * s + 1] = Interval::none_rank;
    const SlotCover& sc = cover[s];
    if (sc.kind == SlotCover::none) continue;
    Interval& I = sw.iv.emplace_back();
    I.full = sc.kind == SlotCover::full;
    I.ua = sc.ua;
    I.ub = sc.ub;
    I.a = sc.a;
    I.b = sc.b;
    I.rank_a = rank_a;
    I.rank_b = rank_b;
    slot_of.push_back(s);
  }
  const size_t n_cover = sw.iv.size();
  if (!solids.empty()) add_solid_intervals(solids, c, Rk, sw);
  sw.run(Rk, [](int n) { return n < SweepWeights::size ? sweep_weights.cover[n] : 1.0 / (n * (n + 1.0)); },
         [](int n) { return n < SweepWeights::size ? sweep_weights.own[n] : 1.0 / (n + 1.0); }, true);
  for (size_t q = 0; q < n_cover; ++q) {
    out.gamma_ji[slot_of[q]] = -sw.iv[q].dN;  // gamma_jk, docs/method.md 3.2
    out.lambda[slot_of[q]] = -sw.iv[q].dL;  // lambda_jk, docs/method.md 3.5
    if (sw.iv[q].full) continue;
    const auto rank = [](int r) { return static_cast<std::uint8_t>(std::min(r, int(Interval::none_rank))); };
    out.rank[2 * slot_of[q]] = rank(sw.iv[q].rank_a);
    out.rank[2 * slot_of[q] + 1] = rank(sw.iv[q].rank_b);
  }
  out.Lambda[k] = sw.Lambda;
  out.E[k] = sw.E;
  bool exposed = false;
  auto arc_end = [&](int owner) {
    ArcEnd e;
    if (owner < 0) return e;
    if (static_cast<size_t>(owner) < n_cover) e.who = nbr.index[slot_of[owner]];
    else e.who = sw.iv[owner].tag;
    return e;
  };
  for (const auto& r : sw.runs) {
    if (!(r.tb - r.ta > opt.min_arc_angle)) continue;
    exposed = true;
    scratch.arcs.push_back({k, r.ta, r.tb, arc_end(r.owner_a), arc_end(r.owner_b), c + Rk * r.ua, c + Rk * r.ub});
  }
  out.free_surface[k] = exposed ? 1 : 0;
}

}  // namespace

void compute_geometry(const std::vector<double>& x, const std::vector<double>& y,
                      const std::vector<double>& R, const Solids& solids,
                      const NeighbourList& nbr, Geometry& geo, const GeometryOptions& opt) {
  const int n = static_cast<int>(x.size());
  const int slots = nbr.offset.empty() ? 0 : nbr.offset[n];
  geo.V.assign(n, 0.0);
  geo.E.assign(n, Vec2(0, 0));
  geo.free_surface.assign(n, 0);
  geo.beta.resize(slots);
  geo.gamma_ij.resize(slots);
  geo.gamma_ji.resize(slots);
  geo.sweep_rank.resize(2 * static_cast<size_t>(slots), Interval::none_rank);  // a guess: old content is fine
  geo.arcs.clear();

  SolidContribution sc;
  sc.V.assign(n, 0.0);
  if (!solids.empty()) {
    if (opt.check_centres) check_centres_in_fluid(x, y, solids);
    check_solids_apart(solids);
    for (int b = 0; b < solids.count(); ++b) {
      if (solids.wall_at(b)) sweep_wall(x, y, R, solids, b, sc);
      else sweep_disc(x, y, R, solids, b, sc);
    }
    std::stable_sort(sc.faces.begin(), sc.faces.end(), [](const SolidFace& a, const SolidFace& b) {
      return a.i != b.i ? a.i < b.i : a.solid < b.solid;
    });
  }
  geo.solid_faces = std::move(sc.faces);
  geo.solid_face_offset.assign(n + 1, 0);
  for (const SolidFace& f : geo.solid_faces) ++geo.solid_face_offset[f.i + 1];
  for (int i = 0; i < n; ++i) geo.solid_face_offset[i + 1] += geo.solid_face_offset[i];

  // Sweep pass: slot (k -> j) receives gamma_jk and lambda_jk (arcs of circle k inside S_j).
  // gamma_jk of slot (k -> j) is that slot's gamma_ji: the sweep writes it in place.
  static thread_local std::vector<double> l, Lam;
  l.resize(slots);
  Lam.assign(n, 0.0);
  static thread_local std::vector<SlotCover> cover_table;
  cover_table.resize(slots);
  std::vector<SlotCover>& cover = cover_table;  // the caller's table in every thread, not their own thread_local
  parallel_for(n, [&](int i) { pair_slot_covers(i, x, y, R, nbr, cover); });
  std::vector<Vec2>& gr = geo.gamma_ji;
  std::vector<double>& lr = l;
  std::vector<double>& Lr = Lam;
  const SweepOutput out{gr.data(), lr.data(), geo.sweep_rank.data(), Lr.data(), geo.E.data(), geo.free_surface.data()};
  const SlotCover* covers = cover.data();
  std::vector<std::vector<ExposedArc>> arcs_of_thread(loop_threads(n));
  parallel_team(n, [&] {
    SweepScratch scratch;  // on this thread's own stack
#pragma omp for schedule(static)
    for (int k = 0; k < n; ++k) sweep_particle(k, x, y, R, solids, nbr, covers, scratch, out, opt);
    arcs_of_thread[omp_get_thread_num()] = std::move(scratch.arcs);
  });
  // Static schedule: thread t holds a contiguous, increasing block, so this keeps particle order.
  for (auto& a : arcs_of_thread) geo.arcs.insert(geo.arcs.end(), a.begin(), a.end());

  // Gather pass: beta_ij = gamma_ij - gamma_ji and V_i (docs/method.md 3.5); each i writes only its own slots.
  parallel_for(n, [&](int i) {
    const Vec2 xi(x[i], y[i]);
    double V = 0.5 * R[i] * Lr[i] + sc.V[i];
    for (int s = nbr.offset[i]; s < nbr.offset[i + 1]; ++s) {
      const int j = nbr.index[s], r = nbr.rev[s];
      geo.gamma_ij[s] = gr[r];
      geo.beta[s] = gr[r] - gr[s];
      V += 0.5 * (R[j] * lr[r] + (Vec2(x[j], y[j]) - xi).dot(gr[r]));
    }
    geo.V[i] = V;
  });
}

}  // namespace fvpm
