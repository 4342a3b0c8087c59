// Analytical derivatives of forward dynamics v̇ = FD(q, v, τ) (ABA derivatives):
//   ∂v̇/∂τ = M⁻¹,   ∂v̇/∂q = −M⁻¹ ∂τ/∂q,   ∂v̇/∂v = −M⁻¹ ∂τ/∂v,
// with ∂τ/∂(q, v) the RNEA derivatives (inverse_dynamics_derivatives.h) evaluated at
// v̇ = FD(q, v, τ) (differentiate ID(q, v, FD(q, v, τ)) = τ). One call: the v̇-free part of
// the RNEA derivatives (which yields M), the bias, the tree-sparse LᵀDL factor of M
// (Featherstone 2005) for v̇, the v̇-dependent part, then tree-sparse solves with the factor
// for the right-hand sides −∂τ/∂q, −∂τ/∂v and 1, row by row, in the outputs' storage.
// Reference: Carpentier & Mansard, "Analytical derivatives of rigid body dynamics
// algorithms", RSS 2018, §IV. The same q-tangent convention as inverse_dynamics_derivatives.h.
#pragma once

#include "robodyn/dynamics/inverse_dynamics_derivatives.h"

namespace robodyn {

/// Row-major storage of the results: the tree-sparse solve works on whole rows.
template <typename T>
using RowMatX = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Results and workspace of forward_dynamics_derivatives, allocated once per Mechanism.
template <typename T>
struct ForwardDynamicsDerivatives {
  explicit ForwardDynamicsDerivatives(const Mechanism& mechanism);

  RowMatX<T> dvdot_dq;    ///< ∂v̇/∂q (nv × nv, q-tangent convention)
  RowMatX<T> dvdot_dv;    ///< ∂v̇/∂v (nv × nv)
  RowMatX<T> dvdot_dtau;  ///< ∂v̇/∂τ = M⁻¹ (nv × nv, symmetric, both triangles)
  VecX<T> vdot;           ///< v̇ = FD(q, v, τ)

  // Workspace. id holds the RNEA workspace and id.tau = τ; id.dtau_dq, id.dtau_dv and
  // id.mass_matrix are not filled (call inverse_dynamics_derivatives for those).
  InverseDynamicsDerivatives<T> id;
  MatX<T> factor;                ///< LᵀDL factor of M (tree_cholesky.h layout)
  std::vector<int> subtree_end;  ///< per coordinate: 1 + its last descendant
};

/// v̇ and its derivatives at (state.q, state.v, tau) into `out`, with optional external
/// wrenches (world frame, one per body, fixed in the world). Allocates nothing.
template <typename T>
void forward_dynamics_derivatives(MechanismState<T>& state, const VecX<T>& tau,
                                  ForwardDynamicsDerivatives<T>& out,
                                  std::type_identity_t<ExternalWrenches<T>> external = {});

namespace detail {
/// Testing hook: false forces the portable (Eigen) row solve instead of the AVX2/FMA kernel
/// that is otherwise used when the CPU has it.
extern bool forward_dynamics_derivatives_simd;
}  // namespace detail

extern template struct ForwardDynamicsDerivatives<double>;
extern template void forward_dynamics_derivatives(MechanismState<double>&, const VecX<double>&,
                                                  ForwardDynamicsDerivatives<double>&,
                                                  std::type_identity_t<ExternalWrenches<double>>);

}  // namespace robodyn
