// What is instantiated for robodyn::Measurement (measurement.cc and measurement_simulation.cc):
// MechanismState, DynamicsResult, mass_matrix, inverse_dynamics, dynamics_bias,
// forward_dynamics_aba, SoftContact::compute, MechanismOde and RungeKutta4Integrator — enough
// to propagate input uncertainties through a simulation.
#pragma once

#include "robodyn/dynamics/dynamics.h"
#include "robodyn/scalars/measurement.h"
#include "robodyn/sim/mechanism_ode.h"
#include "robodyn/sim/runge_kutta4.h"

namespace robodyn {

/// Integrates a mechanism without contact or control (τ = 0) from x = [q; v] by classical RK4
/// with step dt for `steps` steps, calling on_sample(t, x) at t = 0 and after every
/// `sample_every` steps. For T = double (the sim module's instantiation) or Measurement.
template <typename T, typename OnSample>
void simulate_passive(const Mechanism& mechanism, VecX<T> x, double dt, int steps, int sample_every,
                      OnSample&& on_sample) {
  MechanismOde<T> ode(mechanism, nullptr, nullptr);
  RungeKutta4Integrator<T> rk4(ode, dt);
  on_sample(0.0, x);
  for (int k = 1; k <= steps; ++k) {
    rk4.step((k - 1) * dt, x, dt);
    if (k % sample_every == 0) on_sample(k * dt, x);
  }
}

extern template class MechanismState<Measurement>;
extern template struct DynamicsResult<Measurement>;
extern template class MechanismOde<Measurement>;
extern template class RungeKutta4Integrator<Measurement>;

}  // namespace robodyn
