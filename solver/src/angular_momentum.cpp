// Angular momentum: the stage projection and the step balance (angular_momentum.hpp,
// docs/method.md 2.6), then the stage's use of the projection.
#include "fvpm/angular_momentum.hpp"
#include "fvpm/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace fvpm {
namespace {

// z . (a x b) in 2-D.
double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

}  // namespace

namespace {

// The root of i's tree: a chain of ever smaller indices (unite links a root to a smaller one).
int root_of(std::vector<int>& parent, int i) {
  for (;;) {
    const int p = std::atomic_ref<int>(parent[i]).load(std::memory_order_relaxed);
    if (p == i) return i;
    i = p;
  }
}

// Joins the trees of i and j: the larger root is linked to the smaller, so each tree's root is its
// smallest index whatever order the threads link in. A failed link (another thread linked that
// root first) starts again from the new roots.
void unite(std::vector<int>& parent, int i, int j) {
  for (;;) {
    int a = root_of(parent, i), b = root_of(parent, j);
    if (a == b) return;
    if (a < b) std::swap(a, b);
    int expected = a;
    if (std::atomic_ref<int>(parent[a]).compare_exchange_strong(expected, b, std::memory_order_relaxed)) return;
  }
}

}  // namespace

// The components of the overlap graph by a concurrent union-find over the pairs j > i (the pair
// tests are the work, and they run on every thread), then numbered in one serial pass in index
// order: region c is the c-th smallest of the components' lowest indices, the same labels for any
// thread count and any linking order.
void find_regions(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& R,
                  const NeighbourList& nbr, int n_real, Regions& g) {
  const int n = nbr.size();
  std::vector<int>& parent = g.parent;
  parent.resize(n);
  parallel_for(n, [&](int i) { parent[i] = i; });
  parallel_team(n, [&] {
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i)
      for (int q = nbr.offset[i]; q < nbr.offset[i + 1]; ++q) {
        const int j = nbr.index[q];
        if (j > i && supports_overlap(x[j] - x[i], y[j] - y[i], R[i], R[j])) unite(parent, i, j);
      }
  });
  g.label.resize(n);
  g.closed.clear();
  g.count = 0;
  for (int i = 0; i < n; ++i) {
    // parent[i] < i is already its region's root or points straight at it (set below).
    const int r = parent[i] == i ? i : parent[parent[i]];
    parent[i] = r;
    if (r == i) {
      g.label[i] = g.count++;
      g.closed.push_back(1);
    } else {
      g.label[i] = g.label[r];
    }
    if (i >= n_real) g.closed[g.label[i]] = 0;
  }
}

// Mass and centre of mass of each region, over the first label.size() particles.
void RegionMoments::centres(const std::vector<int>& label, int count, const std::vector<double>& x,
                            const std::vector<double>& y, const std::vector<double>& m) {
  M.assign(count, 0.0);
  xc.assign(count, 0.0);
  yc.assign(count, 0.0);
  for (std::size_t i = 0; i < label.size(); ++i) {
    const int c = label[i];
    M[c] += m[i];
    xc[c] += m[i] * x[i];
    yc[c] += m[i] * y[i];
  }
  for (int c = 0; c < count; ++c) {
    xc[c] /= M[c];
    yc[c] /= M[c];
  }
}

// The polar moments are taken about the centres themselves, not as I_0 - M |x_c|^2, which
// cancels digits far from the origin.
double remove_internal_torque(const Regions& g, const std::vector<double>& x, const std::vector<double>& y,
                              const std::vector<double>& m, const std::vector<double>& fx,
                              const std::vector<double>& fy, const std::vector<double>* tau_extra,
                              std::vector<double>& px_rate, std::vector<double>& py_rate, RegionMoments& mom) {
  mom.centres(g.label, g.count, x, y, m);
  const std::size_t n = g.label.size();
  mom.I.assign(g.count, 0.0);
  mom.T.assign(g.count, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const int c = g.label[i];
    const double rx = x[i] - mom.xc[c], ry = y[i] - mom.yc[c];
    mom.I[c] += m[i] * (rx * rx + ry * ry);
    mom.T[c] += cross(rx, ry, fx[i], fy[i]);
    if (tau_extra) mom.T[c] += (*tau_extra)[i];
  }
  double largest = 0;
  std::vector<double>& a = mom.alpha;
  a.assign(g.count, 0.0);
  for (int c = 0; c < g.count; ++c) {
    // A lone particle (I = 0) has no lever arm about its own centre; an open region keeps its torque.
    if (!g.closed[c] || !(mom.I[c] > 0)) continue;
    largest = std::max(largest, std::abs(mom.T[c]));
    a[c] = -mom.T[c] / mom.I[c];
  }
  parallel_for(static_cast<int>(n), [&](int i) {
    const int c = g.label[i];
    if (a[c] == 0) return;
    px_rate[i] -= m[i] * a[c] * (y[i] - mom.yc[c]);  // m alpha z x r = m alpha (-r_y, r_x)
    py_rate[i] += m[i] * a[c] * (x[i] - mom.xc[c]);
  });
  return largest;
}

void StepTorque::begin(const Regions& g, const RegionMoments& stage, const std::vector<double>& x,
                       const std::vector<double>& y, const std::vector<double>& px, const std::vector<double>& py) {
  const int n = static_cast<int>(x.size());
  label_.assign(g.label.begin(), g.label.begin() + n);
  closed_ = g.closed;
  xref_ = stage.xc;
  yref_ = stage.yc;
  L0_.assign(g.count, 0.0);
  T_.assign(g.count, 0.0);
  for (int i = 0; i < n; ++i) {
    const int c = label_[i];
    L0_[c] += cross(x[i] - xref_[c], y[i] - yref_[c], px[i], py[i]);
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
    L_[c] += cross(x[i] - xref_[c], y[i] - yref_[c], rpx[i], rpy[i]) + cross(rx[i], ry[i], px[i], py[i]);
  }
  for (std::size_t c = 0; c < T_.size(); ++c) T_[c] += b * L_[c];
}

void StepTorque::finish(double dt, const std::vector<double>& x, const std::vector<double>& y,
                        const std::vector<double>& m, std::vector<double>& px, std::vector<double>& py) {
  const int count = static_cast<int>(T_.size());
  const std::size_t n = label_.size();
  end_.centres(label_, count, x, y, m);
  L_.assign(count, 0.0);
  end_.I.assign(count, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const int c = label_[i];
    const double rx = x[i] - end_.xc[c], ry = y[i] - end_.yc[c];
    L_[c] += cross(x[i] - xref_[c], y[i] - yref_[c], px[i], py[i]);
    end_.I[c] += m[i] * (rx * rx + ry * ry);
  }
  // The rotation increment -dw z x (x_i - x_c,end) changes L about x_ref by -dw I_end.
  for (int c = 0; c < count; ++c)
    L_[c] = closed_[c] && end_.I[c] > 0 ? (L_[c] - L0_[c] - dt * T_[c]) / end_.I[c] : 0.0;
  parallel_for(static_cast<int>(n), [&](int i) {
    const int c = label_[i];
    if (L_[c] == 0) return;
    px[i] += m[i] * L_[c] * (y[i] - end_.yc[c]);
    py[i] -= m[i] * L_[c] * (x[i] - end_.xc[c]);
  });
}

void begin_internal_forces(const Rates& r, AngularMomentumWork& work) {
  work.f_int_x = r.px;
  work.f_int_y = r.py;
}

void end_internal_forces(const Rates& r, AngularMomentumWork& work) {
  parallel_for(static_cast<int>(r.px.size()), [&](int i) {
    work.f_int_x[i] = r.px[i] - work.f_int_x[i];
    work.f_int_y[i] = r.py[i] - work.f_int_y[i];
  });
}

void remove_internal_torque(const StageView& v, const SurfaceTensionWork* surface_tension, AngularMomentumWork& work,
                            Rates& r) {
  const ParticleState& s = v.s;
  const int n = v.size();
  find_regions(s.x, s.y, s.R, v.nbr, v.n_real, work.regions);
  const std::vector<std::int32_t>& faces = v.geo.solid_face_offset;
  for (int i = 0; i < v.n_real; ++i)
    if (faces[i + 1] > faces[i]) work.regions.closed[work.regions.label[i]] = 0;
  if (surface_tension)
    parallel_for(n, [&](int i) {
      work.f_int_x[i] += surface_tension->fx[i];
      work.f_int_y[i] += surface_tension->fy[i];
    });
  const std::vector<double>* tau = nullptr;
  if (!v.lagrangian()) {
    work.tau_transport.resize(n);
    parallel_for(n, [&](int i) {
      work.tau_transport[i] = (v.tx[i] - v.prim.u[i]) * s.py[i] - (v.ty[i] - v.prim.v[i]) * s.px[i];
    });
    tau = &work.tau_transport;
  }
  remove_internal_torque(work.regions, s.x, s.y, s.m, work.f_int_x, work.f_int_y, tau, r.px, r.py,
                         work.region_moments);
}

}  // namespace fvpm
