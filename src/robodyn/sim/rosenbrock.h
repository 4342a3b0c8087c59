// Rosenbrock ROS2: a linearly implicit, L-stable, second-order method for stiff systems (stiff
// soft contact, high gains), with the Jacobian J = ∂f/∂x of the dynamics taken exactly by
// forward-mode autodiff (one Dual sweep per state coordinate, RigidBodySim.jl's Rodas4P
// showcase):
//   (I − γ h J) k₁ = f(t, x),  (I − γ h J) k₂ = f(t + h, x + h k₁) − 2 k₁,
//   x₁ = x + h (3/2 k₁ + 1/2 k₂),  γ = 1 + 1/√2.
// The controller's τ is held over the step and treated as an input in J (exact for a
// PeriodicController's zero-order hold). Fixed step; double only.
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

 private:
  class HeldTorque;
  double dt_;
  std::unique_ptr<HeldTorque> held_;
  std::unique_ptr<MechanismOde<Dual>> dual_ode_;
  VecX<double> f0_, f1_, k1_, k2_, y_, tau_;
  VecX<Dual> xd_, fd_;
  MatX<double> J_, W_;
  Eigen::PartialPivLU<MatX<double>> lu_;
};

}  // namespace robodyn
