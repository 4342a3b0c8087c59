// Forward dynamics v̇ = M⁻¹ (τ − c + Σ J_bᵀ w_b), two ways:
//   forward_dynamics_cholesky: CRBA + RNEA bias + the tree-sparse LᵀDL solve (tree_cholesky.h);
//   forward_dynamics_aba: the articulated-body algorithm in world coordinates (Featherstone,
//   "Rigid Body Dynamics Algorithms" (2008), §7.3, Table 7.1; world-frame form as in
//   Pinocchio's WORLD convention: no coordinate transforms between bodies).
#pragma once

#include "robodyn/dynamics/dynamics_result.h"
#include "robodyn/dynamics/mechanism_state.h"

namespace robodyn {

/// result.vdot ← forward dynamics; also leaves result.mass_matrix, result.bias and the factor.
template <typename T>
void forward_dynamics_cholesky(MechanismState<T>& state, DynamicsResult<T>& result,
                               const VecX<T>& tau, std::type_identity_t<ExternalWrenches<T>> external = {});

/// result.vdot ← forward dynamics by the articulated-body algorithm.
template <typename T>
void forward_dynamics_aba(MechanismState<T>& state, DynamicsResult<T>& result,
                          const VecX<T>& tau, std::type_identity_t<ExternalWrenches<T>> external = {});

#define ROBODYN_DECLARE_FD(T)                                                              \
  extern template void forward_dynamics_cholesky(MechanismState<T>&, DynamicsResult<T>&,   \
                                                 const VecX<T>&, std::type_identity_t<ExternalWrenches<T>>);     \
  extern template void forward_dynamics_aba(MechanismState<T>&, DynamicsResult<T>&,        \
                                            const VecX<T>&, std::type_identity_t<ExternalWrenches<T>>);
ROBODYN_DECLARE_FD(double)
ROBODYN_DECLARE_FD(Dual)
#undef ROBODYN_DECLARE_FD

}  // namespace robodyn
