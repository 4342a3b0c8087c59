// Integrator<T>: one step of an ODE method on a MechanismOde's state x = [q; v; s]. Fixed-step
// methods take min(dt, h_max); adaptive ones choose their step (never beyond h_max, so the
// simulator can land exactly on controller ticks and samples). All buffers are allocated at
// construction: a step allocates nothing.
#pragma once

#include <memory>
#include <string>

#include "robodyn/sim/mechanism_ode.h"

namespace robodyn {

enum class IntegratorKind {
  rk4,            ///< classical fixed-step Runge–Kutta 4 on x (quaternions drift off |q| = 1)
  munthe_kaas4,   ///< Munthe-Kaas RK4 on the configuration manifold (quaternions stay unit)
  dormand_prince,  ///< adaptive Dormand–Prince 5(4) with abs/rel tolerances
  rosenbrock2      ///< stiff: linearly implicit ROS2 with an autodiff Jacobian (double only)
};

/// "rk4", "mk4" / "munthe-kaas", "dopri5" / "dormand-prince", "ros2" / "rosenbrock";
/// robodyn::Error otherwise.
IntegratorKind integrator_kind_from_name(const std::string& name);
const char* integrator_name(IntegratorKind kind);

struct IntegratorOptions {
  double dt = 1e-3;          ///< fixed step [s]; for adaptive methods the first trial step
  double abs_tol = 1e-6;     ///< adaptive: absolute tolerance per component
  double rel_tol = 1e-6;     ///< adaptive: relative tolerance per component
  double min_step = 1e-10;   ///< adaptive: below this the step fails [s]
  double max_step = 0.05;    ///< adaptive: upper bound [s]
  int jacobian_reuse = 0;    ///< ros2: steps per Jacobian (0: the method's default, 10)
  bool controller_jacobian = true;  ///< ros2: a continuous controller's ∂τ/∂(q, v) in J
  bool rosenbrock_adaptive = false;  ///< ros2: step-size control with abs_tol / rel_tol
};

template <typename T>
class Integrator {
 public:
  explicit Integrator(MechanismOde<T>& ode) : ode_(&ode) {}
  virtual ~Integrator() = default;
  virtual IntegratorKind kind() const = 0;
  /// Advances x from time t by one step of length ≤ h_max; returns the length taken, or 0
  /// when the step failed (controller failure, step size underflow).
  virtual double step(double t, VecX<T>& x, double h_max) = 0;
  /// Drops derivatives cached from the previous step (call after changing x or the
  /// controller's output between steps).
  virtual void invalidate() {}
  /// Dense output: whether interpolate() can evaluate x anywhere within the last step.
  virtual bool has_dense_output() const { return false; }
  /// x at time t within the last step [t₀, t₀ + h] (has_dense_output() only).
  virtual void interpolate(double /*t*/, VecX<T>& /*x*/) const {}
  /// Steps rejected by the error control so far (adaptive methods).
  virtual long rejected_steps() const { return 0; }
  MechanismOde<T>& ode() { return *ode_; }

 protected:
  MechanismOde<T>* ode_;
};

template <typename T>
std::unique_ptr<Integrator<T>> make_integrator(IntegratorKind kind, MechanismOde<T>& ode,
                                               const IntegratorOptions& options);

extern template std::unique_ptr<Integrator<double>> make_integrator(IntegratorKind, MechanismOde<double>&,
                                                                    const IntegratorOptions&);
extern template std::unique_ptr<Integrator<Dual>> make_integrator(IntegratorKind, MechanismOde<Dual>&,
                                                                  const IntegratorOptions&);

}  // namespace robodyn
