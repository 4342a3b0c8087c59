// Adaptive Dormand–Prince 5(4) ("DOPRI5"): an explicit 7-stage pair with the first-same-as-
// last property, the 5th-order solution propagated and the embedded 4th-order one used for
// the error estimate err = ‖(x₅ − x₄) / (abs_tol + rel_tol·max(|x₀|, |x₁|))‖_RMS; the step is
// accepted when err ≤ 1 and rescaled by 0.9·err^(−1/5) (clamped to [0.2, 5]). Dense output:
// the cubic Hermite interpolant of x₀, x₁ and f(x₀), f(x₁) over the last step (third order;
// both slopes are at hand thanks to FSAL), so samples need not shorten the steps.
// Reference: Dormand & Prince, "A family of embedded Runge-Kutta formulae", J. Comp. Appl.
// Math. 6 (1980); Hairer, Nørsett & Wanner, "Solving ODEs I" (1993), §II.4–5, Table 5.2.
#pragma once

#include "robodyn/sim/integrator.h"

namespace robodyn {

template <typename T>
class DormandPrince54Integrator : public Integrator<T> {
 public:
  DormandPrince54Integrator(MechanismOde<T>& ode, const IntegratorOptions& options);
  IntegratorKind kind() const override { return IntegratorKind::dormand_prince; }
  double step(double t, VecX<T>& x, double h_max) override;
  void invalidate() override { have_first_ = false; }
  long rejected_steps() const override { return rejected_; }
  bool has_dense_output() const override { return true; }
  void interpolate(double t, VecX<T>& x) const override;
  /// The step the controller proposes next [s].
  double proposed_step() const { return h_; }

 private:
  IntegratorOptions options_;
  double h_;
  bool have_first_ = false;
  long rejected_ = 0;
  VecX<T> k_[7];
  VecX<T> y_, x5_;
  VecX<T> x0_, f0_, x1_;  // the last step's ends and slopes (f(x₁) is k_[0] after the step)
  double t0_ = 0.0, h_last_ = 0.0;
};

extern template class DormandPrince54Integrator<double>;
extern template class DormandPrince54Integrator<Dual>;

}  // namespace robodyn
