// The Jacobian of a point frame with world-aligned axes: J (6 × nv) maps v to
// [ω_WB; ṗ_W], the angular velocity of `body` and the velocity of its point p_B, both in
// world coordinates. This is what a task-space controller or a contact model uses for a
// foot or a hand (Pinocchio's LOCAL_WORLD_ALIGNED frame Jacobian, MuJoCo's mj_jac), and the
// kernel frame Jacobians are built on (a frame is a body plus a pose in it).
//
// Only the joints that support the body are visited, and only the kinematics of that path
// are computed (from q, one joint transform per supporting joint, composed from the root
// down so that each column is written once in world axes, then shifted to the point), so the
// cost grows with the depth of the body, not with the size of the mechanism; no heap
// allocation. The state's caches are neither used nor written. Columns of joints that do not
// support the body are zero.
// Reference: Featherstone, "Rigid Body Dynamics Algorithms" (2008), §4.2 (eq. 4.20, the
// body Jacobian as motion subspaces of the supporting joints) and §2.8 (changing the
// reference point of a motion vector).
#pragma once

#include <type_traits>

#include "robodyn/dynamics/mechanism_state.h"

namespace robodyn {

/// J (6 × nv, resized if needed): J v = [ω_WB; velocity of the body point p_B], world axes.
template <typename T>
void world_aligned_jacobian(MechanismState<T>& state, BodyId body,
                            const std::type_identity_t<Vec3<T>>& p_B, Mat6X<T>& J);

extern template void world_aligned_jacobian(MechanismState<double>&, BodyId, const Vec3<double>&,
                                            Mat6X<double>&);
extern template void world_aligned_jacobian(MechanismState<Dual>&, BodyId, const Vec3<Dual>&,
                                            Mat6X<Dual>&);

}  // namespace robodyn
