// Angular momentum: the stage projection and the step balance (angular_momentum.hpp,
// docs/method.md 2.6).
#include "fvpm/angular_momentum.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace fvpm {
namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];  // path halving
    i = parent[i];
  }
  return i;
}

// z . (a x b) in 2-D.
double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

}  // namespace

void find_regions(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& R,
                  const NeighbourList& nbr, int n_real, Regions& g) {
  const int n = nbr.size();
  g.parent.resize(n);
  std::iota(g.parent.begin(), g.parent.end(), 0);
  for (int i = 0; i < n; ++i)
    for (int q = nbr.offset[i]; q < nbr.offset[i + 1]; ++q) {
      const int j = nbr.index[q];
      if (j < i || !supports_overlap(x[j] - x[i], y[j] - y[i], R[i], R[j])) continue;
      const int a = find_root(g.parent, i), b = find_root(g.parent, j);
      if (a != b) g.parent[std::max(a, b)] = std::min(a, b);  // the root stays the lowest index
    }
  // Roots are the lowest index of their region, so numbering at the roots in index order labels
  // every particle after its root: one pass.
  g.label.resize(n);
  g.closed.clear();
  g.count = 0;
  for (int i = 0; i < n; ++i) {
    const int r = find_root(g.parent, i);
    if (r == i) {
      g.label[i] = g.count++;
      g.closed.push_back(1);
    } else {
      g.label[i] = g.label[r];
    }
    if (i >= n_real) g.closed[g.label[i]] = 0;
  }
}

void RegionMoments::compute(const std::vector<int>& label, int count, const std::vector<double>& x,
                            const std::vector<double>& y, const std::vector<double>& m) {
  const std::size_t n = label.size();
  M.assign(count, 0.0);
  xc.assign(count, 0.0);
  yc.assign(count, 0.0);
  I.assign(count, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const int c = label[i];
    M[c] += m[i];
    xc[c] += m[i] * x[i];
    yc[c] += m[i] * y[i];
  }
  for (int c = 0; c < count; ++c) {
    xc[c] /= M[c];
    yc[c] /= M[c];
  }
  // About the centre itself (not I_0 - M |x_c|^2, which cancels digits far from the origin).
  for (std::size_t i = 0; i < n; ++i) {
    const int c = label[i];
    const double rx = x[i] - xc[c], ry = y[i] - yc[c];
    I[c] += m[i] * (rx * rx + ry * ry);
  }
}

double remove_internal_torque(const Regions& g, const std::vector<double>& x, const std::vector<double>& y,
                              const std::vector<double>& m, const std::vector<double>& fx,
                              const std::vector<double>& fy, const std::vector<double>* tau_extra,
                              std::vector<double>& px_rate, std::vector<double>& py_rate, RegionMoments& mom) {
  mom.compute(g.label, g.count, x, y, m);
  const std::size_t n = g.label.size();
  std::vector<double>& T = mom.M;  // the masses are not needed again: reuse the storage
  std::fill(T.begin(), T.end(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const int c = g.label[i];
    T[c] += cross(x[i] - mom.xc[c], y[i] - mom.yc[c], fx[i], fy[i]);
    if (tau_extra) T[c] += (*tau_extra)[i];
  }
  double largest = 0;
  for (int c = 0; c < g.count; ++c) {
    // A lone particle (I = 0) has no lever arm about its own centre; an open region keeps its torque.
    if (!g.closed[c] || !(mom.I[c] > 0)) T[c] = 0;
    largest = std::max(largest, std::abs(T[c]));
    T[c] /= mom.I[c] > 0 ? mom.I[c] : 1.0;  // now -alpha
  }
  for (std::size_t i = 0; i < n; ++i) {
    const int c = g.label[i];
    if (T[c] == 0) continue;
    // m alpha z x r = m alpha (-r_y, r_x), alpha = -T/I
    px_rate[i] += m[i] * T[c] * (y[i] - mom.yc[c]);
    py_rate[i] -= m[i] * T[c] * (x[i] - mom.xc[c]);
  }
  return largest;
}

void StepTorque::begin(const Regions& g, const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<double>& m, const std::vector<double>& px, const std::vector<double>& py) {
  const int n = static_cast<int>(x.size());
  label_.assign(g.label.begin(), g.label.begin() + n);
  closed_ = g.closed;
  ref_.compute(label_, g.count, x, y, m);
  L0_.assign(g.count, 0.0);
  T_.assign(g.count, 0.0);
  for (int i = 0; i < n; ++i) {
    const int c = label_[i];
    L0_[c] += cross(x[i] - ref_.xc[c], y[i] - ref_.yc[c], px[i], py[i]);
  }
}

// dL/dt of a region about its fixed reference point: sum (x_i - x_ref) x F_i + x_dot_i x p_i.
void StepTorque::add_stage(double b, const std::vector<double>& x, const std::vector<double>& y,
                           const std::vector<double>& px, const std::vector<double>& py,
                           const std::vector<double>& rx, const std::vector<double>& ry,
                           const std::vector<double>& rpx, const std::vector<double>& rpy) {
  L_.assign(T_.size(), 0.0);
  for (std::size_t i = 0; i < label_.size(); ++i) {
    const int c = label_[i];
    L_[c] += cross(x[i] - ref_.xc[c], y[i] - ref_.yc[c], rpx[i], rpy[i]) + cross(rx[i], ry[i], px[i], py[i]);
  }
  for (std::size_t c = 0; c < T_.size(); ++c) T_[c] += b * L_[c];
}

void StepTorque::finish(double dt, const std::vector<double>& x, const std::vector<double>& y,
                        const std::vector<double>& m, std::vector<double>& px, std::vector<double>& py) {
  const int count = static_cast<int>(T_.size());
  end_.compute(label_, count, x, y, m);
  L_.assign(count, 0.0);
  for (std::size_t i = 0; i < label_.size(); ++i) {
    const int c = label_[i];
    L_[c] += cross(x[i] - ref_.xc[c], y[i] - ref_.yc[c], px[i], py[i]);
  }
  // The rotation increment -dw z x (x_i - x_c,end) changes L about x_ref by -dw I_end.
  for (int c = 0; c < count; ++c)
    L_[c] = closed_[c] && end_.I[c] > 0 ? (L_[c] - L0_[c] - dt * T_[c]) / end_.I[c] : 0.0;
  for (std::size_t i = 0; i < label_.size(); ++i) {
    const int c = label_[i];
    if (L_[c] == 0) continue;
    px[i] += m[i] * L_[c] * (y[i] - end_.yc[c]);
    py[i] -= m[i] * L_[c] * (x[i] - end_.xc[c]);
  }
}

}  // namespace fvpm
