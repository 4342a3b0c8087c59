// Definitions of RungeKutta4Integrator<T>; included by runge_kutta4.cc and by users who
// need other scalar types (docs/design.md#generic-scalars).
#pragma once

#include <algorithm>
#include <string>

#include "robodyn/common/error.h"
#include "robodyn/sim/runge_kutta4.h"

namespace robodyn {

template <typename T>
RungeKutta4Integrator<T>::RungeKutta4Integrator(MechanismOde<T>& ode, double dt)
    : Integrator<T>(ode), dt_(dt) {
  if (!(dt > 0)) throw Error("RK4: the step must be positive (got " + std::to_string(dt) + " s)");
  for (VecX<T>* k : {&k1_, &k2_, &k3_, &k4_, &y_}) k->setZero(ode.nx());
}

template <typename T>
double RungeKutta4Integrator<T>::step(double t, VecX<T>& x, double h_max) {
  const double h = std::min(dt_, h_max);
  MechanismOde<T>& f = *this->ode_;
  bool ok = f.derivatives(t, x, k1_);
  y_ = x + (0.5 * h) * k1_;
  ok &= f.derivatives(t + 0.5 * h, y_, k2_);
  y_ = x + (0.5 * h) * k2_;
  ok &= f.derivatives(t + 0.5 * h, y_, k3_);
  y_ = x + h * k3_;
  ok &= f.derivatives(t + h, y_, k4_);
  x += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
  return ok ? h : 0.0;
}

}  // namespace robodyn
