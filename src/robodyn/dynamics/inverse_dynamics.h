// Inverse dynamics τ = M(q) v̇ + c(q, v) − Σ J_bᵀ w_b by the recursive Newton–Euler
// algorithm, in world coordinates; the dynamics bias c is the same pass with v̇ = 0.
// Reference: Featherstone, "Rigid Body Dynamics Algorithms" (2008), §5.3 (Table 5.1);
// gravity enters as a fictitious upward acceleration of the world (a_0 = −g).
#pragma once

#include "robodyn/dynamics/dynamics_result.h"
#include "robodyn/dynamics/mechanism_state.h"

namespace robodyn {

/// tau (nv) ← M v̇ + c − Σ J_bᵀ w_b; uses result's per-body workspace.
template <typename T>
void inverse_dynamics(MechanismState<T>& state, DynamicsResult<T>& result,
                      const VecX<T>& vdot, VecX<T>& tau,
                      std::type_identity_t<ExternalWrenches<T>> external = {});

/// c (nv) ← C(q, v) v + g(q) − Σ J_bᵀ w_b (inverse dynamics at v̇ = 0).
template <typename T>
void dynamics_bias(MechanismState<T>& state, DynamicsResult<T>& result, VecX<T>& c,
                   std::type_identity_t<ExternalWrenches<T>> external = {});

/// result.mass_matrix and result.bias together, sharing the kinematics pass.
template <typename T>
void mass_matrix_and_bias(MechanismState<T>& state, DynamicsResult<T>& result,
                          std::type_identity_t<ExternalWrenches<T>> external = {});

#define ROBODYN_DECLARE_ID(T)                                                                  \
  extern template void inverse_dynamics(MechanismState<T>&, DynamicsResult<T>&,                \
                                        const VecX<T>&, VecX<T>&, \
                                        std::type_identity_t<ExternalWrenches<T>>);                                  \
  extern template void dynamics_bias(MechanismState<T>&, DynamicsResult<T>&,                   \
                                     VecX<T>&, std::type_identity_t<ExternalWrenches<T>>);                \
  extern template void mass_matrix_and_bias(MechanismState<T>&, DynamicsResult<T>&,            \
                                            std::type_identity_t<ExternalWrenches<T>>);
ROBODYN_DECLARE_ID(double)
ROBODYN_DECLARE_ID(Dual)
#undef ROBODYN_DECLARE_ID

}  // namespace robodyn
