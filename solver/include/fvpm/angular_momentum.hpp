#pragma once
// Angular momentum of the particle system (docs/method.md 2.6). On an irregular cloud beta_ij is
// not along x_j - x_i, so the interparticle forces (AUSM+-up pressure and advection, the
// moving-interface remainder, the viscous traction) are equal and opposite but not collinear:
// they conserve momentum and still exert a net torque, which turns a drop at rest. Two parts,
// both always on:
//  * in every stage, per connected region, the rates get the rigid rotation field that cancels
//    the net torque of the region's internal terms (remove_internal_torque);
//  * per step, the Runge-Kutta update's own defect of the quadratic invariant sum x_i x p_i is
//    removed (StepTorque).
// Gravity is external: its torque stays. Two kinds of region are left as they are (open):
//  * one that holds a mirror ghost, the modelled half of a region that straddles the symmetry
//    line: the whole of it has no net internal torque by symmetry, and the ghosts' forces on the
//    real half are external to it;
//  * one in contact with a wall or disc: a rigid rotation is not a motion the solid allows, and
//    the solid's reaction to the field would leave a net force (docs/method.md 2.6).
// Every sum runs serially in particle order: the same bits on any number of threads. The regions
// are found on every thread, and numbered so that they too do not depend on the thread count.
// The stage's part (AngularMomentumWork and the functions after it) wraps the first.
#include <vector>

#include "fvpm/neighbours.hpp"
#include "fvpm/stage.hpp"
#include "fvpm/surface_tension.hpp"

namespace fvpm {

// Connected regions of overlapping supports (the components of the pair graph).
struct Regions {
  std::vector<int> label;    // region of each particle, in [0, count), numbered by lowest index
  std::vector<char> closed;  // per region: 1 if its particles are all real (index < n_real)
  int count = 0;
  std::vector<int> parent;   // scratch of find_regions: the union-find forest
};

// Regions of the n = nbr.size() particles at (x, y) with supports R; particles n_real..n-1 are
// mirror ghosts (n_real = n without a symmetry line). Pairs of the Verlet skin that do not
// overlap are not connections. Region c is the one with the c-th smallest lowest index.
void find_regions(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& R,
                  const NeighbourList& nbr, int n_real, Regions& regions);

// Per-region sums: mass, centre of mass; polar moment of inertia about it, the torque removed
// and the angular acceleration of the removal (remove_internal_torque).
struct RegionMoments {
  std::vector<double> M, xc, yc, I, T, alpha;
  // M, xc, yc over the first label.size() particles (x, y, m may be longer: mirror ghosts follow).
  void centres(const std::vector<int>& label, int count, const std::vector<double>& x, const std::vector<double>& y,
               const std::vector<double>& m);
};

// Adds to the momentum rates (px_rate, py_rate) of each closed region the field
// m_i alpha z x (x_i - x_c), alpha = -T / I, T the region's torque of the internal forces
// (fx, fy) plus tau_extra (a torque per particle, e.g. of the transport velocity). The field has
// no net force (sum m_i (x_i - x_c) = 0), no strain, and torque exactly -T about any point. Of
// all force fields with zero net force and torque -T it is the smallest in sum |f_i|^2 / m_i:
// the least change of the accelerations. The region sums are left in `mom`. Returns max |T| over
// the closed regions.
double remove_internal_torque(const Regions& g, const std::vector<double>& x, const std::vector<double>& y,
                              const std::vector<double>& m, const std::vector<double>& fx,
                              const std::vector<double>& fy, const std::vector<double>* tau_extra,
                              std::vector<double>& px_rate, std::vector<double>& py_rate, RegionMoments& mom);

// Scratch of the stage's torque removal: the stage's regions and their sums (the step's
// StepTorque starts from those of its first stage), the momentum rates of the internal terms, the
// transport velocity's torque per particle.
struct AngularMomentumWork {
  Regions regions;
  RegionMoments region_moments;
  std::vector<double> f_int_x, f_int_y, tau_transport;
};

// Around the interparticle terms (the fluxes, the remainder, the viscous tractions): the momentum
// rates before them, then what they added, into work.f_int_x, f_int_y.
void begin_internal_forces(const Rates& r, AngularMomentumWork& work);
void end_internal_forces(const Rates& r, AngularMomentumWork& work);

// The stage's internal torque removed per connected region (docs/method.md 2.6): internal are the
// forces of end_internal_forces, cohesion (the forces of surface_tension, if given) and the
// torque sum (x_dot_i - u_i) x p_i of a transport velocity other than u, the interparticle
// exchange's kinematic part. Gravity is external. A region with a particle on a wall or disc is
// left as it is: a rigid rotation is not a motion the solid allows, whose reaction would take up
// the field's normal part and leave a net tangential force (a 15 deg film on a wall drifts 0.16 L
// sideways).
void remove_internal_torque(const StageView& v, const SurfaceTensionWork* surface_tension, AngularMomentumWork& work,
                            Rates& r);

// The step's angular momentum balance per closed region. Runge-Kutta methods conserve linear
// invariants but not the quadratic sum x_i x p_i: even where no stage's rates carry a torque,
// an RK2 step changes it by dt^2/4 sum (xdot_i^1 - xdot_i^0) x (F_i^1 - F_i^0). finish() sets
// each region's angular momentum to its start value plus dt sum_k b_k T_k, the Runge-Kutta
// quadrature of the stages' own torques (every external torque included), by a rigid rotation
// increment of the momenta. Regions are those of the step's first stage.
class StepTorque {
 public:
  // At the start of the step: the regions of the first stage, their sums from
  // remove_internal_torque on the same state (the centres are the reference points), the state.
  void begin(const Regions& g, const RegionMoments& stage, const std::vector<double>& x,
             const std::vector<double>& y, const std::vector<double>& px, const std::vector<double>& py);
  // A stage with weight b of Y_n+1 = Y_n + dt sum_k b_k L(Y_k): its state and rates.
  void add_stage(double b, const std::vector<double>& x, const std::vector<double>& y,
                 const std::vector<double>& px, const std::vector<double>& py, const std::vector<double>& rx,
                 const std::vector<double>& ry, const std::vector<double>& rpx, const std::vector<double>& rpy);
  // Corrects the momenta (px, py) of the step's end state.
  void finish(double dt, const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& m,
              std::vector<double>& px, std::vector<double>& py);

 private:
  std::vector<int> label_;    // the first stage's regions, real particles only
  std::vector<char> closed_;
  std::vector<double> xref_, yref_;  // the regions' centres of mass at the start of the step
  RegionMoments end_;
  std::vector<double> L0_, T_, L_;
};

}  // namespace fvpm
