#pragma once
// Explicit strong-stability-preserving Runge-Kutta (Shu-Osher form, docs/method.md 8.1), 2 or 3 stages.
// The first stage's geometry also gives the step's stable dt and the diagnostics of the state.
#include "fvpm/physics.hpp"

namespace fvpm {

class Integrator {
 public:
  explicit Integrator(int stages);
  int stages() const { return stages_; }
  // Stage 1 at the current state: geometry, primitives and rates into w (read diagnostics here).
  void begin_step(const ParticleState& s, const Physics& ph, StageWork& w, PhaseTimers& t);
  // Completes the step with dt using the rates from begin_step.
  void finish_step(ParticleState& s, double dt, const Physics& ph, StageWork& w, PhaseTimers& t);

 private:
  int stages_;
  ParticleState y0_, y1_;
  Rates r0_, r_;
  StepTorque torque_;  // the step's angular momentum balance (angular_momentum.hpp)
};

}  // namespace fvpm
