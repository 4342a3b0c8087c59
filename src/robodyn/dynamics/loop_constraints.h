// Loop-joint constraints and constrained forward dynamics for mechanisms with kinematic
// loops (Mechanism::loop_joints, e.g. Drake's <loop_joint> in the Strandbeest URDF).
// A loop joint between body1 (frame J1 = X_1J) and body2 (frame J2 = X_2J) keeps J2 on J1
// up to the joint's motion: with T the joint's constraint-force subspace (6 × (6 − n_J), Tᵀ S = 0)
// in world coordinates, the velocity constraint is K v = Tᵀ (V₂ − V₁) = 0 and its time
// derivative K v̇ = −k with k = Tᵀ[(J̇₂v − J̇₁v) − V₁ ×ₘ (V₂ − V₁)] (T is fixed in body1).
// Baumgarte stabilization (Baumgarte 1972; Featherstone, RBDA §8.3) adds kd K v + kp e with
// e the position error of J2 in J1 projected on T. The dynamics
//   M v̇ + c = τ − Kᵀ λ,   K v̇ = −k_s
// are solved as in RBDA §8.5 (the "Schur complement" route): M = LᵀDL by the tree-sparse
// factorization, Z = K L⁻¹ D^{-1/2} row by row (each loop joint's row touches only the
// coordinates on its two paths to the root), A = K M⁻¹ Kᵀ = Z Zᵀ over shared coordinates,
// then a Cholesky factorization of A with diagonal pivoting that stops at its numerical
// rank: it picks an independent set of constraints, so redundant ones (a planar four-bar: 5
// rows, rank 2) get λ = 0 and the others are solved exactly. Rows whose diagonal entry of A
// is already below the threshold (constraints the mechanism satisfies identically, such as
// a planar linkage's out-of-plane rows) never enter A. No heap allocation after the
// workspace is built.
#pragma once

#include <string>
#include <vector>

#include "robodyn/dynamics/dynamics_result.h"
#include "robodyn/dynamics/mechanism_state.h"

namespace robodyn {

struct LoopConstraintOptions {
  bool stabilize = true;  ///< Baumgarte terms on (RigidBodyDynamics.jl's default)
  double kp = 100.0;      ///< [1/s²]
  double kd = 20.0;       ///< [1/s]: critical damping with kp = 100
  /// A pivot below this fraction of A's largest diagonal entry ends the factorization: the
  /// remaining constraints depend on the chosen ones (rounding in A is ~1e-16 relative).
  double rank_tolerance = 1e-10;
};

/// Number of scalar loop constraints: Σ over loop joints of 6 − n_J (revolute/prismatic 5,
/// planar 3, spherical 3, fixed 6).
int num_loop_constraints(const Mechanism& mechanism);

/// Everything the constrained dynamics compute, preallocated for one mechanism.
template <typename T>
struct ConstrainedDynamicsWorkspace {
  explicit ConstrainedDynamicsWorkspace(const Mechanism& mechanism);

  int nc = 0;      ///< constraint rows
  int rank = 0;    ///< independent constraints found by the last solve
  MatX<T> K;       ///< constraint Jacobian, nc × nv (rows in loop-joint order)
  VecX<T> k;       ///< bias: K v̇ = −k, nc [1/s² or m/s²]
  VecX<T> e;       ///< position error projected on each constraint, nc [rad or m]
  VecX<T> k_s;     ///< stabilized bias used by the last solve, nc
  VecX<T> lambda;  ///< multipliers, nc (zero on redundant rows) [N m or N]
  VecX<T> free_vdot;  ///< M⁻¹ (τ − c), nv

  // Structure (built once) and workspace (not part of the interface).
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> T_J;  ///< per loop joint: T in J1
  std::vector<int> row_begin;            ///< per loop joint: first row; plus nc at the end
  std::vector<std::vector<int>> path_dofs;        ///< per loop joint: coordinates on both paths, ascending
  std::vector<std::vector<std::pair<int, double>>> k_cols;  ///< per loop joint: K's columns and signs
  std::vector<std::vector<int>> shared;  ///< per pair (a ≤ b, packed): common path coordinates
  MatX<T> Zt;      ///< nv × nc: Zᵀ = D^{-1/2} L⁻ᵀ Kᵀ
  MatX<T> A;       ///< nc × nc: K M⁻¹ Kᵀ (lower triangle)
  /// nc × nc: pivoted Cholesky factor, column j for pivot j (row-major: the updates take
  /// dot products of rows)
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> L;
  VecX<T> d, y;    ///< nc: remaining pivots, forward-substitution result
  VecX<T> rhs;     ///< nv: M⁻¹ Kᵀ λ
  VecX<T> scale;   ///< nv: D^{-1/2} of M's factor
  std::vector<int> pivot;                ///< chosen rows in pivot order
  std::vector<char> chosen;              ///< per row: 0 candidate, 1 chosen, 2 dependent from the start
  std::vector<int> candidates;           ///< rows still eligible as pivots
  std::vector<int> row_loop;             ///< per row: its loop joint
};

/// K, k and e of the loop constraints at the state, into the workspace.
template <typename T>
void loop_constraints(MechanismState<T>& state, ConstrainedDynamicsWorkspace<T>& workspace);

/// The same into caller-owned matrices (allocates a workspace; for tools and tests).
template <typename T>
void loop_constraints(MechanismState<T>& state, MatX<T>& K, VecX<T>& k, VecX<T>& e);

/// Constrained forward dynamics: result.vdot; λ, K, k, k_s and the rank in the workspace.
/// External wrenches as in forward_dynamics.h. Allocation-free.
template <typename T>
void constrained_forward_dynamics(MechanismState<T>& state, DynamicsResult<T>& result, const VecX<T>& tau,
                                  ConstrainedDynamicsWorkspace<T>& workspace,
                                  const LoopConstraintOptions& options = {},
                                  std::type_identity_t<ExternalWrenches<T>> external = {});

/// The same with λ copied out (allocates a workspace per call).
template <typename T>
void constrained_forward_dynamics(MechanismState<T>& state, DynamicsResult<T>& result, const VecX<T>& tau,
                                  VecX<T>& lambda, const LoopConstraintOptions& options = {});

struct LoopClosureReport {
  double residual = 0.0;  ///< ‖e‖ at the end
  int iterations = 0;
  bool converged = false;  ///< residual ≤ tolerance
  std::string worst_loop_joint;  ///< the loop joint with the largest error at the end
  double worst_error = 0.0;      ///< its ‖e‖
};

/// Projects q onto the loop-closure manifold by damped Gauss–Newton (Levenberg–Marquardt) on
/// the position errors, moving only one-coordinate joints (the state's q is updated; v is
/// set to zero). A loop that cannot close leaves converged false and names the worst joint.
LoopClosureReport close_loops_report(MechanismState<double>& state, double tolerance = 1e-12,
                                     int max_iterations = 100);
/// The final ‖e‖ of close_loops_report.
double close_loops(MechanismState<double>& state, double tolerance = 1e-12, int max_iterations = 100);

#define ROBODYN_DECLARE_LOOPS(T)                                                                          \
  extern template struct ConstrainedDynamicsWorkspace<T>;                                                 \
  extern template void loop_constraints(MechanismState<T>&, ConstrainedDynamicsWorkspace<T>&);            \
  extern template void loop_constraints(MechanismState<T>&, MatX<T>&, VecX<T>&, VecX<T>&);                \
  extern template void constrained_forward_dynamics(MechanismState<T>&, DynamicsResult<T>&, const VecX<T>&, \
                                                    ConstrainedDynamicsWorkspace<T>&, const LoopConstraintOptions&, \
                                                    std::type_identity_t<ExternalWrenches<T>>);           \
  extern template void constrained_forward_dynamics(MechanismState<T>&, DynamicsResult<T>&, const VecX<T>&, \
                                                    VecX<T>&, const LoopConstraintOptions&);
ROBODYN_DECLARE_LOOPS(double)
ROBODYN_DECLARE_LOOPS(Dual)
#undef ROBODYN_DECLARE_LOOPS

}  // namespace robodyn
