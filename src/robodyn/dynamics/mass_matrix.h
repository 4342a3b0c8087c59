// Joint-space mass matrix M(q) by the composite-rigid-body algorithm, in world coordinates.
// Reference: Featherstone, "Rigid Body Dynamics Algorithms" (2008), §6.2 (Table 6.2), in
// the world-frame form of RigidBodyDynamics.jl: with composite inertias I^c and motion
// subspaces S in world, F_k = I^c_{body(k)} S_k and M_ik = S_iᵀ F_k for every ancestor i of
// k (zero elsewhere).
#pragma once

#include "robodyn/dynamics/dynamics_result.h"
#include "robodyn/dynamics/mechanism_state.h"

namespace robodyn {

/// M (nv × nv, resized by the caller) ← M(q). Both triangles are written.
template <typename T>
void mass_matrix(MechanismState<T>& state, MatX<T>& M);

extern template void mass_matrix(MechanismState<double>&, MatX<double>&);
extern template void mass_matrix(MechanismState<Dual>&, MatX<Dual>&);

}  // namespace robodyn
