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
  const int* ancestors = m.dof_ancestors().data();
  const int* offsets = m.dof_ancestor_offsets().data();
  if (const int k = tree_ltdl_factor(result.factor, ancestors, offsets); k >= 0) throw_singular_coordinate(m, k, "forward_dynamics_cholesky");
  result.vdot = tau - result.bias;
  tree_ltdl_solve(result.factor, ancestors, offsets, result.vdot.data());
}

}  // namespace robodyn
