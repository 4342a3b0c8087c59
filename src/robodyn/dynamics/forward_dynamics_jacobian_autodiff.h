// Jacobians of forward dynamics v̇ = FD(q, v, τ) by forward-mode automatic differentiation:
// the articulated-body algorithm evaluated in robodyn::Dual (one tangent per sweep), nv
// sweeps for q, nv for v and nv for τ. The q sweeps seed q̇ = Q(q) e_k (the map v ↦ q̇ of
// velocity_to_configuration_derivative), so ∂v̇/∂q follows the q-tangent convention of
// inverse_dynamics_derivatives.h (nv × nv). The q, v and τ sweeps share what they can: the v
// sweeps keep the positions cache, the τ sweeps every kinematic cache.
// A reference for the analytical derivatives (forward_dynamics_derivatives.h) and a
// fallback for anything they do not cover.
// Reference: Griewank & Walther, "Evaluating Derivatives", 2nd ed., ch. 3 (tangent mode).
#pragma once

#include <vector>

#include "robodyn/dynamics/dynamics_result.h"
#include "robodyn/dynamics/mechanism_state.h"

namespace robodyn {

/// Results and workspace (a Dual state and result), allocated once per Mechanism.
struct ForwardDynamicsJacobianAutodiff {
  explicit ForwardDynamicsJacobianAutodiff(const Mechanism& mechanism);

  MatX<double> dvdot_dq, dvdot_dv, dvdot_dtau;  ///< nv × nv each
  VecX<double> vdot;                            ///< FD(q, v, τ)

  // Workspace.
  MechanismState<Dual> state;
  DynamicsResult<Dual> result;
  VecX<Dual> tau;
  std::vector<Force<Dual>> external;
};

/// The three Jacobians at (state.q, state.v, tau), with optional external wrenches (world
/// frame, one per body, held fixed). Allocates nothing.
void forward_dynamics_jacobian_autodiff(const MechanismState<double>& state, const VecX<double>& tau,
                                        ForwardDynamicsJacobianAutodiff& out,
                                        ExternalWrenches<double> external = {});

}  // namespace robodyn
