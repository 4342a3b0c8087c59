// Geometric Jacobians in world coordinates (about the world origin), point Jacobians, and
// the bias terms J̇v. Column k of the body Jacobian is the world-frame motion subspace S_k
// for coordinates supporting the body and not the base, −S_k for those supporting the base
// and not the body (RigidBodyDynamics.jl's path rule), zero elsewhere.
// Reference: Featherstone, "Rigid Body Dynamics Algorithms" (2008), §4.2 (eq. 4.20).
#pragma once

#include "robodyn/dynamics/mechanism_state.h"

namespace robodyn {

/// J (6 × nv): J v = twist of `body` relative to `base`, in world coordinates.
template <typename T>
void geometric_jacobian(MechanismState<T>& state, BodyId body, BodyId base, Mat6X<T>& J);

/// J expressed in frame F instead: each column transformed by X_FW (e.g. X_WB.inverse()
/// for the body frame).
template <typename T>
void transform_jacobian(Mat6X<T>& J, const Transform<T>& X_FW);

/// Jp (3 × nv): Jp v = world velocity of the point fixed to `body` at p_B (body frame).
template <typename T>
void point_jacobian(MechanismState<T>& state, BodyId body, const Vec3<T>& p_B,
                    Eigen::Matrix<T, 3, Eigen::Dynamic>& Jp);

/// J̇v for geometric_jacobian(body, base): relative spatial acceleration at v̇ = 0, world.
template <typename T>
Motion<T> jacobian_dot_times_v(MechanismState<T>& state, BodyId body, BodyId base);

/// J̇p v: classical acceleration of the body point p_B at v̇ = 0, world [m/s²].
template <typename T>
Vec3<T> point_jacobian_dot_times_v(MechanismState<T>& state, BodyId body, const Vec3<T>& p_B);

/// Pose of frame B relative to frame A: X_AB = X_WA⁻¹ X_WB.
template <typename T>
Transform<T> relative_transform(MechanismState<T>& state, BodyId A, BodyId B);

#define ROBODYN_DECLARE_JAC(T)                                                               \
  extern template void geometric_jacobian(MechanismState<T>&, BodyId, BodyId, Mat6X<T>&);    \
  extern template void transform_jacobian(Mat6X<T>&, const Transform<T>&);                   \
  extern template void point_jacobian(MechanismState<T>&, BodyId, const Vec3<T>&,            \
                                      Eigen::Matrix<T, 3, Eigen::Dynamic>&);                 \
  extern template Motion<T> jacobian_dot_times_v(MechanismState<T>&, BodyId, BodyId);        \
  extern template Vec3<T> point_jacobian_dot_times_v(MechanismState<T>&, BodyId,             \
                                                     const Vec3<T>&);                        \
  extern template Transform<T> relative_transform(MechanismState<T>&, BodyId, BodyId);
ROBODYN_DECLARE_JAC(double)
ROBODYN_DECLARE_JAC(Dual)
#undef ROBODYN_DECLARE_JAC

}  // namespace robodyn
