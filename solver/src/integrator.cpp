#include "fvpm/integrator.hpp"
#include "fvpm/parallel.hpp"

#include <chrono>
#include <stdexcept>

namespace fvpm {
namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// out = a * y0 + b * (y + dt * r), element-wise over the evolving fields (R is constant).
// One parallel region for all fields: a region's fork/join costs more than this loop's work.
void combine(ParticleState& out, double a, const ParticleState& y0, double b, const ParticleState& y,
             double dt, const Rates& r) {
  const int n = y.size();
  parallel_for(n, [&](int i) {
    out.x[i] = a * y0.x[i] + b * (y.x[i] + dt * r.x[i]);
    out.y[i] = a * y0.y[i] + b * (y.y[i] + dt * r.y[i]);
    out.m[i] = a * y0.m[i] + b * (y.m[i] + dt * r.m[i]);
    out.px[i] = a * y0.px[i] + b * (y.px[i] + dt * r.px[i]);
    out.py[i] = a * y0.py[i] + b * (y.py[i] + dt * r.py[i]);
    out.V_evolved[i] = a * y0.V_evolved[i] + b * (y.V_evolved[i] + dt * r.V[i]);
  });
  for (std::size_t k = 0; k < y.body.size(); ++k) out.body[k] = a * y0.body[k] + b * (y.body[k] + dt * r.body[k]);
}

// out = y, field by field in one parallel region (a vector's operator= copies on one thread).
void copy_state(ParticleState& out, const ParticleState& y) {
  const int n = y.size();
  out.resize(n);
  parallel_for(n, [&](int i) { out.copy_particle(i, y, i); });
  out.body = y.body;
}

void add_stage_torque(StepTorque& torque, double b, const ParticleState& y, const Rates& r) {
  torque.add_stage(b, y.x, y.y, y.px, y.py, r.x, r.y, r.px, r.py);
}

}  // namespace

Integrator::Integrator(int stages) : stages_(stages) {
  if (stages != 2 && stages != 3) throw std::invalid_argument("rk_stages must be 2 or 3");
}

void Integrator::begin_step(const ParticleState& s, const Physics& ph, StageWork& w, PhaseTimers& t) {
  ph.prepare(s, w, t);
  ph.rates(s, w, r0_, t);
}

// With each stage's rates the step also sums the stages' torques (StepTorque): their weights b_k
// in Y_n+1 = Y_n + dt sum_k b_k L(Y_k) are (1/2, 1/2) for RK2 and (1/6, 1/6, 2/3) for RK3.
void Integrator::finish_step(ParticleState& s, double dt, const Physics& ph, StageWork& w, PhaseTimers& t) {
  const double b01 = stages_ == 2 ? 0.5 : 1.0 / 6.0;
  double t0 = now();
  torque_.begin(w.angular_momentum.regions, w.angular_momentum.region_moments, s.x, s.y, s.px, s.py);
  add_stage_torque(torque_, b01, s, r0_);
  copy_state(y0_, s);  // into existing capacity: no allocation once warm
  copy_state(y1_, s);
  combine(y1_, 0.0, y0_, 1.0, y0_, dt, r0_);  // Y1 = Yn + dt L(Yn)
  t.integration += now() - t0;
  ph.prepare(y1_, w, t);
  ph.rates(y1_, w, r_, t);
  t0 = now();
  add_stage_torque(torque_, b01, y1_, r_);
  if (stages_ == 2) {
    combine(s, 0.5, y0_, 0.5, y1_, dt, r_);  // Yn+1 = Yn/2 + (Y1 + dt L(Y1))/2
  } else {
    ParticleState& y2 = s;
    combine(y2, 0.75, y0_, 0.25, y1_, dt, r_);  // Y2 = 3/4 Yn + 1/4 (Y1 + dt L(Y1))
    t.integration += now() - t0;
    ph.prepare(y2, w, t);
    ph.rates(y2, w, r_, t);
    t0 = now();
    add_stage_torque(torque_, 2.0 / 3.0, y2, r_);
    copy_state(y1_, y2);
    combine(s, 1.0 / 3.0, y0_, 2.0 / 3.0, y1_, dt, r_);  // Yn+1 = 1/3 Yn + 2/3 (Y2 + dt L(Y2))
  }
  torque_.finish(dt, s.x, s.y, s.m, s.px, s.py);
  t.integration += now() - t0;
}

}  // namespace fvpm
