// Classical fixed-step Runge–Kutta 4 on x = [q; v; s], treating q as a vector: quaternion
// coordinates leave the unit sphere by the method's truncation error (the simulator can
// renormalize; MuntheKaas4Integrator does not need to).
// Reference: Hairer, Nørsett & Wanner, "Solving Ordinary Differential Equations I" (1993),
// §II.1, Table 1.2 (the "3/8"-free classical tableau).
#pragma once

#include "robodyn/sim/integrator.h"

namespace robodyn {

template <typename T>
class RungeKutta4Integrator : public Integrator<T> {
 public:
  RungeKutta4Integrator(MechanismOde<T>& ode, double dt);
  IntegratorKind kind() const override { return IntegratorKind::rk4; }
  double step(double t, VecX<T>& x, double h_max) override;
  double dt() const { return dt_; }

 private:
  double dt_;
  VecX<T> k1_, k2_, k3_, k4_, y_;
};

extern template class RungeKutta4Integrator<double>;
extern template class RungeKutta4Integrator<Dual>;

}  // namespace robodyn
