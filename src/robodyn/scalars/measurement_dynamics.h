// What is instantiated for robodyn::Measurement (measurement.cc): MechanismState,
// DynamicsResult, mass_matrix, inverse_dynamics, dynamics_bias, forward_dynamics_aba,
// SoftContact::compute, MechanismOde and RungeKutta4Integrator — enough to propagate input
// uncertainties through a simulation.
#pragma once

#include "robodyn/dynamics/dynamics.h"
#include "robodyn/scalars/measurement.h"
#include "robodyn/sim/mechanism_ode.h"
#include "robodyn/sim/runge_kutta4.h"

namespace robodyn {

extern template class MechanismState<Measurement>;
extern template struct DynamicsResult<Measurement>;
extern template class MechanismOde<Measurement>;
extern template class RungeKutta4Integrator<Measurement>;

}  // namespace robodyn
