#pragma once
// Angular sweep over one circle cut into arcs by covering and excluded intervals (docs/method.md 3.7).
// Internal to the geometry; shared by the particle-circle sweep and the body-circle sweep.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "fvpm/vec2.hpp"

namespace fvpm::detail {

constexpr double two_pi = 2.0 * std::numbers::pi;

// Angle of a unit vector in [0, 2 pi).
inline double angle_of(const Vec2& u) {
  const double a = std::atan2(u.y(), u.x());
  return a < 0.0 ? a + two_pi : a;
}

struct Interval {
  Vec2 ua, ub;        // unit vectors (from the circle centre) at the CCW start and end
  double a = 0, b = 0;  // their angles in [0, 2 pi)
  bool full = false;      // covers the whole circle
  bool excluded = false;  // a solid: sub-arcs under it are outside the fluid domain
  int tag = 0;            // caller's label (e.g. the solid code)
  // Positions of the start and end events in the sorted event list: in, the caller's guess
  // (those of the previous sweep of the same circle, none_rank if unknown); out, the actual ones.
  static constexpr int none_rank = 255;
  int rank_a = none_rank, rank_b = none_rank;
  // outputs: sum over the covered, non-excluded sub-arcs under this interval of weight(n) N, weight(n) L
  Vec2 dN{0, 0};
  double dL = 0;
  // internal: prefix sums at the start and end events
  Vec2 PNa{0, 0}, PNb{0, 0};
  double PLa = 0, PLb = 0;
};

// A run of exposed sub-arcs (covered by nothing, excluded by nothing).
struct ExposedRun {
  double ta, tb;  // angles, tb > ta (tb may exceed 2 pi after merging across angle 0)
  Vec2 ua, ub;
  int owner_a, owner_b;  // interval index that ends at ta / starts at tb, -1 if none
};

class CircleSweep {
 public:
  std::vector<Interval> iv;
  std::vector<ExposedRun> runs;
  Vec2 E{0, 0};       // sum of exposed normal integrals
  double Lambda = 0;  // sum over non-excluded sub-arcs of own_weight(n) L

  void clear() { iv.clear(); }

  // weight(n): factor of a covered sub-arc with n covering intervals (n >= 1);
  // own_weight(n): factor for Lambda on every non-excluded sub-arc (n >= 0).
  template <class Weight, class OwnWeight>
  void run(double radius, Weight weight, OwnWeight own_weight, bool want_runs) {
    runs.clear();
    int n = 0, ne = 0, m = 0;
    for (Interval& I : iv) {
      I.dN = Vec2(0, 0);
      I.dL = 0;
      if (I.full || I.a > I.b) (I.excluded ? ne : n) += 1;  // active at angle 0
      if (!I.full) m += 2;
    }
    // Sorted by angle; starts before ends at equal angles (no zero-length exposed gaps where
    // circles meet), then by interval index (Event::operator<). Particles move little between
    // stages, so the guessed ranks usually are the sorted order already: the events are placed
    // there and an insertion sort, linear on sorted input, checks and finishes the order. Without
    // a consistent guess (new intervals, a changed neighbour list): std::sort. Either way the
    // result is the one sorted order; the guess changes only the cost.
    bool guessed = m <= Interval::none_rank;
    if (guessed) {
      // Every rank < m and m events: the guess is a permutation exactly when no slot keeps the
      // filler, which the insertion sort checks as it goes.
      events_.assign(m, Event::filler());
      for (int k = 0; k < static_cast<int>(iv.size()) && guessed; ++k) {
        const Interval& I = iv[k];
        if (I.full) continue;
        guessed = I.rank_a < m && I.rank_b < m;
        if (!guessed) break;
        events_[I.rank_a] = Event::start_of(I.a, k);
        events_[I.rank_b] = Event::end_of(I.b, k);
      }
      for (int p = 0; p < m && guessed; ++p) {
        const Event e = events_[p];
        guessed = !e.is_filler();
        int q = p;
        for (; q > 0 && e < events_[q - 1]; --q) events_[q] = events_[q - 1];
        events_[q] = e;
      }
    }
    if (!guessed) {
      events_.clear();
      for (int k = 0; k < static_cast<int>(iv.size()); ++k) {
        const Interval& I = iv[k];
        if (I.full) continue;
        events_.push_back(Event::start_of(I.a, k));
        events_.push_back(Event::end_of(I.b, k));
      }
      std::sort(events_.begin(), events_.end());
    }
    Vec2 PN(0, 0), u_prev(1, 0);
    double PL = 0, t_prev = 0;
    int owner_prev = -1;
    E = Vec2(0, 0);
    Lambda = 0;
    bool open = false;
    ExposedRun cur{};
    // Inlined: a call per event (prologue, spills of the captured sums) cost more than its body.
    auto sub_arc = [&](const Vec2& u, double t, int owner_next) __attribute__((always_inline)) {
      const double dt = t - t_prev;
      if (!(dt > 0.0)) return;
      if (ne > 0) {
        if (open) { runs.push_back(cur); open = false; }
        return;
      }
      const Vec2 N = radius * rot_cw(u - u_prev);
      const double L = radius * dt;
      Lambda += own_weight(n) * L;
      if (n > 0) {
        const double w = weight(n);
        PN += w * N;
        PL += w * L;
        if (open) { runs.push_back(cur); open = false; }
      } else {
        E += N;
        if (want_runs) {
          if (!open) { cur = {t_prev, t, u_prev, u, owner_prev, owner_next}; open = true; }
          cur.tb = t; cur.ub = u; cur.owner_b = owner_next;
        }
      }
    };
    int rank = 0;
    for (const Event& e : events_) {
      const int k = e.k();
      const bool start = e.start();
      Interval& I = iv[k];
      (start ? I.rank_a : I.rank_b) = rank++;
      const Vec2& u = start ? I.ua : I.ub;
      const double angle = e.angle;
      sub_arc(u, angle, k);
      if (start) { I.PNa = PN; I.PLa = PL; (I.excluded ? ne : n) += 1; }
      else       { I.PNb = PN; I.PLb = PL; (I.excluded ? ne : n) -= 1; }
      u_prev = u;
      t_prev = angle;
      owner_prev = k;
    }
    sub_arc(Vec2(1, 0), two_pi, -1);
    if (open) runs.push_back(cur);
    // A run through angle 0 was cut in two: join its pieces.
    if (runs.size() >= 2 && runs.front().owner_a == -1 && runs.back().owner_b == -1) {
      ExposedRun& last = runs.back();
      last.tb = runs.front().tb + two_pi;
      last.ub = runs.front().ub;
      last.owner_b = runs.front().owner_b;
      runs.erase(runs.begin());
    }
    for (Interval& I : iv) {
      if (I.excluded) continue;
      if (I.full) { I.dN = PN; I.dL = PL; }
      else if (I.a <= I.b) { I.dN = I.PNb - I.PNa; I.dL = I.PLb - I.PLa; }
      else { I.dN = PN - I.PNa + I.PNb; I.dL = PL - I.PLa + I.PLb; }
    }
  }

 private:
  // An interval end: its angle, then 0 for a start or 1 for an end, then the interval index in
  // one integer, so that the order (angle, start first, index) takes at most two comparisons.
  struct Event {
    double angle;
    std::uint32_t tie;
    static Event start_of(double a, int k) { return {a, static_cast<std::uint32_t>(k)}; }
    static Event end_of(double b, int k) { return {b, 0x80000000u | static_cast<std::uint32_t>(k)}; }
    static Event filler() { return {0.0, 0xffffffffu}; }  // no interval has index 2^31 - 1
    bool is_filler() const { return tie == 0xffffffffu; }
    int k() const { return static_cast<int>(tie & 0x7fffffffu); }
    bool start() const { return (tie >> 31) == 0; }
    bool operator<(const Event& q) const { return angle < q.angle || (angle == q.angle && tie < q.tie); }
  };
  std::vector<Event> events_;
};

// Angle in [0, 2 pi) of theta in (-2 pi, 4 pi).
inline double wrap_angle(double theta) {
  if (theta < 0.0) return theta + two_pi;
  if (theta >= two_pi) return theta - two_pi;
  return theta;
}

// Cosine of the half-angle of the arc of circle (c, Rc) inside the disc (x, r), d = |x - c|
// (law of cosines), clamped against round-off.
inline double cover_cos(double d, double Rc, double r) {
  return std::clamp((d * d + Rc * Rc - r * r) / (2.0 * d * Rc), -1.0, 1.0);
}

// Interval of a circle covered on [theta - delta, theta + delta]: e = (cos theta, sin theta) is the
// direction to the covering centre, cd = cos delta. The end vectors (for the arc normals) come from
// e and cd without trigonometry; the end angles (for the arc lengths and the event order) from
// theta and delta, which the caller may share between the two circles of a pair.
// Returns false when round-off leaves no arc (an empty cut); a cut that closes up becomes full.
// set_cut_ends is the part after the end vectors ua, ub (sd = sin delta, sin_of_cos(cd)).
inline bool set_cut_ends(Interval& I, const Vec2& ua, const Vec2& ub, double cd, double sd, double theta,
                         double delta) {
  I.ua = ua;
  I.ub = ub;
  I.a = wrap_angle(theta - delta);
  I.b = wrap_angle(theta + delta);
  I.full = false;
  if (!(sd > 0.0) || I.a == I.b) {
    if (cd > 0.0) return false;
    I.full = true;
  }
  return true;
}

inline double sin_of_cos(double cd) { return std::sqrt(std::max(0.0, 1.0 - cd * cd)); }

inline bool set_cut_interval(Interval& I, const Vec2& e, double cd, double theta, double delta) {
  const double sd = sin_of_cos(cd);
  return set_cut_ends(I, Vec2(e.x() * cd + e.y() * sd, e.y() * cd - e.x() * sd),  // rotate e by -delta
                      Vec2(e.x() * cd - e.y() * sd, e.y() * cd + e.x() * sd),      // rotate e by +delta
                      cd, sd, theta, delta);
}

// Interval of circle (c, Rc) covered by the disc (x, r), d = |x - c| with |Rc - r| < d < Rc + r.
inline bool set_cover_interval(Interval& I, const Vec2& c, double Rc, const Vec2& x, double r, double d) {
  const Vec2 e = (x - c) / d;
  const double cd = cover_cos(d, Rc, r);
  return set_cut_interval(I, e, cd, angle_of(e), std::acos(cd));
}

}  // namespace fvpm::detail
