// Analytical derivatives of inverse dynamics τ = ID(q, v, v̇) (RNEA derivatives):
// ∂τ/∂q and ∂τ/∂v by one recursive pass over the tree in world coordinates, with M = ∂τ/∂v̇
// (the CRBA) as a by-product. Reference: Carpentier & Mansard, "Analytical derivatives of
// rigid body dynamics algorithms", RSS 2018 (derived again in robodyn's conventions: the
// derivation is in inverse_dynamics_derivatives_impl.h and docs/dynamics.md).
//
// q-tangent convention: derivatives with respect to q are with respect to the perturbation
// q ⊕ δ, δ ∈ R^nv in v-space, so ∂τ/∂q is nv × nv for every joint type:
//   (∂τ/∂q) δ = d/dε τ(q ⊕ εδ, v, v̇) at ε = 0,   d/dε (q ⊕ εδ) at 0 = Q(q) δ,
// with Q(q) the map v ↦ q̇ of velocity_to_configuration_derivative (joint_kinematics.h).
// For every joint this is the body-frame perturbation X_J(q ⊕ δ) = X_J(q) exp(S δ) to first
// order (quaternions: q ⊗ [1; δ_ω/2]; floating positions: p + R δ_v). Any retraction with that
// first derivative, e.g. normalize(q + Q(q) δ), gives the same matrices.
#pragma once

#include <vector>

#include "robodyn/dynamics/dynamics_result.h"
#include "robodyn/dynamics/mechanism_state.h"

namespace robodyn {

/// Results and workspace of inverse_dynamics_derivatives, allocated once per Mechanism.
/// Entries of the matrices outside the tree pattern (coordinates on different branches)
/// are structurally zero: set at construction and never written.
template <typename T>
struct InverseDynamicsDerivatives {
  explicit InverseDynamicsDerivatives(const Mechanism& mechanism);

  MatX<T> dtau_dq;      ///< ∂τ/∂q (nv × nv, q-tangent convention above)
  MatX<T> dtau_dv;      ///< ∂τ/∂v (nv × nv)
  MatX<T> mass_matrix;  ///< M = ∂τ/∂v̇ (nv × nv, both triangles)
  VecX<T> tau;          ///< τ = ID(q, v, v̇) − Σ J_bᵀ w_b

  // Workspace (world coordinates about the world origin; not part of the interface).
  // Per body: composite inertia, composite inertia rate, own and subtree momentum, subtree
  // forces (internal and external), spatial acceleration.
  std::vector<SpatialInertia<T>> Ic, Ic_dot;
  std::vector<Vec6<T>> h, Hc, F, Fext, a;
  // Per velocity coordinate (6 × nv): ψ = V_λ × S, β = (V_b + V_λ) × S, α = a_λ × S + V_λ × ψ
  // (motions), P = Ic S, Q = İc S − S ×* Hc, the column forces G (q) and K (v), and
  // E = −S ×* Fext_c (forces).
  Mat6X<T> psi, beta, alpha, P, Q, G, K, E;
};

/// ∂τ/∂q, ∂τ/∂v, M and τ at (state.q, state.v, vdot) into `out`, with optional external
/// wrenches (world frame, about the world origin, one per body: the same argument as
/// inverse_dynamics; they are fixed in the world, so they do not depend on q or v).
/// Allocates nothing.
template <typename T>
void inverse_dynamics_derivatives(MechanismState<T>& state, const VecX<T>& vdot,
                                  InverseDynamicsDerivatives<T>& out,
                                  std::type_identity_t<ExternalWrenches<T>> external = {});

extern template struct InverseDynamicsDerivatives<double>;
extern template void inverse_dynamics_derivatives(MechanismState<double>&, const VecX<double>&,
                                                  InverseDynamicsDerivatives<double>&,
                                                  std::type_identity_t<ExternalWrenches<double>>);

}  // namespace robodyn
