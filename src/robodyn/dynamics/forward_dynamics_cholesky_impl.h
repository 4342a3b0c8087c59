#pragma once

#include "robodyn/dynamics/forward_dynamics.h"
#include "robodyn/dynamics/inverse_dynamics.h"
#include "robodyn/dynamics/tree_cholesky.h"

namespace robodyn {

template <typename T>
void forward_dynamics_cholesky(MechanismState<T>& state, DynamicsResult<T>& result,
                               const VecX<T>& tau, std::type_identity_t<ExternalWrenches<T>> external) {
  const Mechanism& m = state.mechanism();
  mass_matrix_and_bias(state, result, external);
  result.factor = result.mass_matrix;
  tree_ltdl_factor(result.factor, m.dof_parent());
  result.vdot = tau - result.bias;
  tree_ltdl_solve(result.factor, m.dof_parent(), result.vdot.data());
}

}  // namespace robodyn
