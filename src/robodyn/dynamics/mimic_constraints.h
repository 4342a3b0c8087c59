// URDF <mimic> couplings as rows of the loop-constraint workspace (loop_constraints.h):
// q_j − multiplier · q_m − offset = 0 is holonomic and linear in q, so its row of K is the
// constant e_jᵀ − multiplier · e_mᵀ, its bias k is 0 (K̇ = 0) and its position error e the
// residual itself. Each coupling is a constraint group of one row after the loop joints'; its
// "path" (the coordinates the LᵀDL-based solve touches) is the ancestors of the two
// coordinates. The constrained dynamics, Baumgarte stabilization and close_loops then treat
// loops and couplings alike. docs/editing.md#mimic-joints says why constraints and not
// Pinocchio 3's coordinate elimination.
#pragma once

#include <string>

#include "robodyn/dynamics/loop_constraints.h"

namespace robodyn {

/// Appends one group per coupling to a workspace whose loop-joint groups are set up.
template <typename T>
void add_mimic_groups(const Mechanism& m, ConstrainedDynamicsWorkspace<T>& w);

/// Fills the couplings' rows of K, k and e at the state.
template <typename T>
void mimic_constraints(MechanismState<T>& state, ConstrainedDynamicsWorkspace<T>& w);

/// The loop joint's or the mimicking joint's name of constraint group `group`.
std::string constraint_group_name(const Mechanism& m, int group);

#define ROBODYN_DECLARE_MIMIC(T)                                                             \
  extern template void add_mimic_groups(const Mechanism&, ConstrainedDynamicsWorkspace<T>&); \
  extern template void mimic_constraints(MechanismState<T>&, ConstrainedDynamicsWorkspace<T>&);
ROBODYN_DECLARE_MIMIC(double)
ROBODYN_DECLARE_MIMIC(Dual)
#undef ROBODYN_DECLARE_MIMIC

}  // namespace robodyn
