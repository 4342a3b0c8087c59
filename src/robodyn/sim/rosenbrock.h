// Rosenbrock ROS2: a linearly implicit, L-stable, second-order method for stiff systems (stiff
// soft contact, high gains), with the Jacobian J = ∂f/∂x of the dynamics taken exactly by
// forward-mode autodiff (one Dual sweep per state coordinate, RigidBodySim.jl's Rodas4P
// showcase):
//   (I − γ h J) k₁ = f(t, x),  (I − γ h J) k₂ = f(t + h, x + h k₁) − 2 k₁,
//   x₁ = x + h (3/2 k₁ + 1/2 k₂),  γ = 1 + 1/√2.
// The controller's τ is held over the step (exact for a PeriodicController's zero-order hold).
// A continuous controller (period() == 0) is treated as a function of (q, v): its ∂τ/∂(q, v)
// is taken by forward differences of compute() and enters J through the Dual sweep, so stiff
// PD gains are implicit too. Fixed step; double only.
// ROS2 is a W-method: it stays second order for any matrix in place of J (the J-dependent
// terms cancel in the order conditions), so J and the LU of I − γhJ are kept for
// `jacobian_reuse` steps and refreshed sooner only when the number of active contacts changes
// (a contact appearing or leaving changes the stiff modes); the LU is also redone when h changes.
// Optionally adaptive (set_error_control; IntegratorOptions::rosenbrock_adaptive in simulate).
// Reference: Verwer, Spee, Blom & Hundsdorfer, "A second-order Rosenbrock method applied to
// photochemical dispersion problems", SIAM J. Sci. Comput. 20 (1999), eq. 2.3; Hairer &
// Wanner, "Solving ODEs II" (1996), §IV.7.
#pragma once

#include <Eigen/LU>
#include <memory>

#include "robodyn/sim/integrator.h"

namespace robodyn {

class Rosenbrock2Integrator : public Integrator<double> {
 public:
  Rosenbrock2Integrator(MechanismOde<double>& ode, double dt);
  ~Rosenbrock2Integrator() override;
  IntegratorKind kind() const override { return IntegratorKind::rosenbrock2; }
  double step(double t, VecX<double>& x, double h_max) override;
  double dt() const { return dt_; }
  /// J = ∂f/∂x at (t, x) with τ held at `tau` (nx × nx), for tests.
  void jacobian(double t, const VecX<double>& x, const VecX<double>& tau, MatX<double>& J);
  /// Steps a Jacobian is used for (≥ 1; 1 = a fresh J every step; default 10).
  void set_jacobian_reuse(int steps);
  int jacobian_reuse() const { return reuse_; }
  /// Whether a continuous controller's ∂τ/∂(q, v) enters J (default true).
  void set_controller_jacobian(bool on) { controller_jacobian_ = on; }
  long jacobian_evaluations() const { return jacobians_; }
  /// Step-size control from the embedded first-order solution x + h k₁ (Verwer et al. §2):
  /// err = ‖h (k₁ + k₂) / 2 / (abs_tol + rel_tol·|x|)‖_RMS ≤ 1, h ← 0.9 h err^(−1/2); dt is
  /// the first trial step. Never beyond h_max (ticks, samples) nor max_step.
  void set_error_control(const IntegratorOptions& options);
  bool adaptive() const { return adaptive_; }
  long rejected_steps() const override { return rejected_; }
  /// The J the last step used (controller part included), nx × nx.
  const MatX<double>& last_jacobian() const { return J_; }

 private:
  class HeldTorque;
  void controller_derivative(double t, const VecX<double>& x);
  double dt_;
  int reuse_ = 10, age_ = 0, contacts_at_jacobian_ = -1;
  bool have_jacobian_ = false, controller_jacobian_ = true;
  double h_factored_ = 0.0;
  long jacobians_ = 0;
  bool adaptive_ = false;
  IntegratorOptions error_;
  double h_ = 0.0;
  long rejected_ = 0;
  MechanismState<double> fd_state_;
  VecX<double> tau0_, tau_fd_;
  MatX<double> dtau_;  // nv × (nq + nv): the controller's ∂τ/∂(q, v), zero when held
  std::unique_ptr<HeldTorque> held_;
  std::unique_ptr<MechanismOde<Dual>> dual_ode_;
  VecX<double> f0_, f1_, k1_, k2_, y_, tau_;
  VecX<Dual> xd_, fd_;
  MatX<double> J_, W_;
  Eigen::PartialPivLU<MatX<double>> lu_;
};

}  // namespace robodyn
