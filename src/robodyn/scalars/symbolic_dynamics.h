// What is instantiated for robodyn::Symbolic (symbolic.cc, only with GiNaC):
// MechanismState, DynamicsResult, mass_matrix, inverse_dynamics, dynamics_bias,
// mass_matrix_and_bias; and the closed-form Lagrangian terms of a mechanism.
#pragma once

#include "robodyn/dynamics/dynamics_result.h"
#include "robodyn/dynamics/inverse_dynamics.h"
#include "robodyn/dynamics/mass_matrix.h"
#include "robodyn/dynamics/mechanism_state.h"
#include "robodyn/scalars/symbolic.h"

namespace robodyn {

extern template class MechanismState<Symbolic>;
extern template struct DynamicsResult<Symbolic>;

}  // namespace robodyn
