// Per-joint-type maps on coordinates (joint.h documents q, v and S of each type):
// the joint transform X_J(q), q̇ ↔ v, normalization, zero and random configurations.
// These dispatch on the joint type once per joint; the dynamics passes do not call them in
// their inner loops (they group joints by type instead).
#pragma once

#include <random>

#include "robodyn/model/joint.h"

namespace robodyn {

/// X_J(q): pose of the child (after motion) in the joint frame (before motion).
template <typename T>
Transform<T> joint_transform(const Joint& j, const T* q) {
  switch (j.type) {
    case JointType::fixed: return Transform<T>();
    case JointType::revolute:
      return Transform<T>(axis_angle_to_rotation<T>(j.axis.cast<T>(), q[0]), Vec3<T>::Zero());
    case JointType::prismatic: return Transform<T>(Mat3<T>::Identity(), j.axis.cast<T>() * q[0]);
    case JointType::floating:
      return Transform<T>(quaternion_to_rotation<T>(Vec4<T>(q[0], q[1], q[2], q[3])),
                          Vec3<T>(q[4], q[5], q[6]));
    case JointType::planar:
      return Transform<T>(axis_angle_to_rotation<T>(j.axis.cast<T>(), q[2]),
                          j.planar_x.cast<T>() * q[0] + j.planar_y.cast<T>() * q[1]);
    case JointType::spherical:
      return Transform<T>(quaternion_to_rotation<T>(Vec4<T>(q[0], q[1], q[2], q[3])), Vec3<T>::Zero());
  }
  return Transform<T>();
}

/// q̇ from v. Quaternions: q̇ = ½ q ⊗ [0; ω] (ω in the child frame).
template <typename T>
void velocity_to_configuration_derivative(const Joint& j, const T* q, const T* v, T* qdot) {
  switch (j.type) {
    case JointType::fixed: return;
    case JointType::revolute:
    case JointType::prismatic: qdot[0] = v[0]; return;
    case JointType::floating:
    case JointType::spherical: {
      const Vec4<T> quat(q[0], q[1], q[2], q[3]);
      const Vec4<T> d = quaternion_multiply<T>(quat, Vec4<T>(T(0), v[0], v[1], v[2])) * T(0.5);
      for (int i = 0; i < 4; ++i) qdot[i] = d[i];
      if (j.type == JointType::floating) {
        const Vec3<T> pdot = quaternion_to_rotation<T>(quat) * Vec3<T>(v[3], v[4], v[5]);
        for (int i = 0; i < 3; ++i) qdot[4 + i] = pdot[i];
      }
      return;
    }
    case JointType::planar: {
      using std::cos;
      using std::sin;
      const T c = cos(q[2]), s = sin(q[2]);
      qdot[0] = c * v[0] - s * v[1];
      qdot[1] = s * v[0] + c * v[1];
      qdot[2] = v[2];
      return;
    }
  }
}

/// v from q̇ (the inverse map on the tangent space; q must be normalized).
template <typename T>
void configuration_derivative_to_velocity(const Joint& j, const T* q, const T* qdot, T* v) {
  switch (j.type) {
    case JointType::fixed: return;
    case JointType::revolute:
    case JointType::prismatic: v[0] = qdot[0]; return;
    case JointType::floating:
    case JointType::spherical: {
      const Vec4<T> conj(q[0], -q[1], -q[2], -q[3]);
      const Vec4<T> w = quaternion_multiply<T>(conj, Vec4<T>(qdot[0], qdot[1], qdot[2], qdot[3])) * T(2);
      v[0] = w[1];
      v[1] = w[2];
      v[2] = w[3];
      if (j.type == JointType::floating) {
        const Vec3<T> vb = quaternion_to_rotation<T>(Vec4<T>(q[0], q[1], q[2], q[3])).transpose() *
                           Vec3<T>(qdot[4], qdot[5], qdot[6]);
        for (int i = 0; i < 3; ++i) v[3 + i] = vb[i];
      }
      return;
    }
    case JointType::planar: {
      using std::cos;
      using std::sin;
      const T c = cos(q[2]), s = sin(q[2]);
      v[0] = c * qdot[0] + s * qdot[1];
      v[1] = -s * qdot[0] + c * qdot[1];
      v[2] = qdot[2];
      return;
    }
  }
}

/// Projects q onto the configuration manifold (unit quaternions).
template <typename T>
void normalize_configuration(const Joint& j, T* q) {
  if (j.type != JointType::floating && j.type != JointType::spherical) return;
  using std::sqrt;
  const T n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (int i = 0; i < 4; ++i) q[i] /= n;
}

/// Whether the quaternion of a floating/spherical joint has unit norm within `tol`.
inline bool is_configuration_normalized(const Joint& j, const double* q, double tol = 1e-10) {
  if (j.type != JointType::floating && j.type != JointType::spherical) return true;
  const double n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  return std::abs(n2 - 1.0) <= tol;
}

/// The zero configuration (identity quaternions).
template <typename T>
void zero_configuration(const Joint& j, T* q) {
  for (int i = 0; i < j.nq; ++i) q[i] = T(0);
  if (j.type == JointType::floating || j.type == JointType::spherical) q[0] = T(1);
}

/// A random configuration as RigidBodyDynamics.jl's rand!: uniform unit quaternions,
/// positions in [−0.5, 0.5]³ for floating joints, N(0, 1) for the other coordinates.
template <typename Rng>
void random_configuration(const Joint& j, Rng& rng, double* q) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> box(-0.5, 0.5);
  if (j.type == JointType::floating || j.type == JointType::spherical) {
    Vec4<double> quat(normal(rng), normal(rng), normal(rng), normal(rng));
    quat.normalize();
    for (int i = 0; i < 4; ++i) q[i] = quat[i];
    if (j.type == JointType::floating)
      for (int i = 4; i < 7; ++i) q[i] = box(rng);
    return;
  }
  for (int i = 0; i < j.nq; ++i) q[i] = normal(rng);
}

}  // namespace robodyn
