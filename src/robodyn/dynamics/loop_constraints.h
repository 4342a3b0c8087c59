// Loop-joint constraints and constrained forward dynamics for mechanisms with kinematic
// loops (Mechanism::loop_joints, e.g. Drake's <loop_joint> in the Strandbeest URDF).
// A loop joint between body1 (frame J1 = X_1J) and body2 (frame J2 = X_2J) keeps J2 on J1
// up to the joint's motion: with T the joint's constraint-force subspace (6 × (6 − n_J), Tᵀ S = 0)
// in world coordinates, the velocity constraint is K v = Tᵀ (V₂ − V₁) = 0 and its time
// derivative K v̇ = −k with k = Tᵀ[(J̇₂v − J̇₁v) − V₁ ×ₘ (V₂ − V₁)] (T is fixed in body1).
// Baumgarte stabilization (Baumgarte 1972; Featherstone, RBDA §8.3) adds kd K v + kp e with
// e the position error of J2 in J1 projected on T. The dynamics
//   M v̇ + c = τ − Kᵀ λ,   K v̇ = −k_s
// are solved through M⁻¹ (tree LᵀDL) and a rank-revealing solve for λ, so redundant
// constraints (a planar four-bar) work (RigidBodyDynamics.jl's dynamics!, rbd_reference §1b).
#pragma once

#include "robodyn/dynamics/dynamics_result.h"
#include "robodyn/dynamics/mechanism_state.h"

namespace robodyn {

struct LoopConstraintOptions {
  bool stabilize = true;  ///< Baumgarte terms on (RigidBodyDynamics.jl's default)
  double kp = 100.0;      ///< [1/s²]
  double kd = 20.0;       ///< [1/s]: critical damping with kp = 100
};

/// Number of scalar loop constraints: Σ over loop joints of 6 − n_J.
int num_loop_constraints(const Mechanism& mechanism);

/// K (nc × nv), k (nc) and the position error e (nc) of the loop constraints at the state.
template <typename T>
void loop_constraints(MechanismState<T>& state, MatX<T>& K, VecX<T>& k, VecX<T>& e);

/// Constrained forward dynamics: result.vdot, and the multipliers λ (nc) in `lambda`.
template <typename T>
void constrained_forward_dynamics(MechanismState<T>& state, DynamicsResult<T>& result, const VecX<T>& tau,
                                  VecX<T>& lambda, const LoopConstraintOptions& options = {});

/// Projects q onto the loop-closure manifold by damped Gauss–Newton (Levenberg–Marquardt) on
/// the position errors, moving only one-coordinate joints; returns the final ‖e‖ (the state's
/// q is updated).
double close_loops(MechanismState<double>& state, double tolerance = 1e-12, int max_iterations = 100);

extern template void loop_constraints(MechanismState<double>&, MatX<double>&, VecX<double>&, VecX<double>&);
extern template void constrained_forward_dynamics(MechanismState<double>&, DynamicsResult<double>&,
                                                  const VecX<double>&, VecX<double>&, const LoopConstraintOptions&);

}  // namespace robodyn
