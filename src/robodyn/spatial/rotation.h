// Rotations: unit quaternions (layout [w x y z], docs/design.md#conventions), rotation matrices, URDF
// roll-pitch-yaw, and the SO(3) exponential and logarithm.
// Reference: Murray, Li & Sastry, "A Mathematical Introduction to Robotic Manipulation",
// §2.2 (Rodrigues' formula), and Sola, "Quaternion kinematics for the error-state Kalman
// filter" (2017), §2.4 and §4.4 (the Hamilton convention used here).
#pragma once

#include "robodyn/spatial/types.h"

namespace robodyn {

/// Rotation matrix of the unit quaternion q = [w x y z] (not renormalized).
template <typename T>
inline Mat3<T> quaternion_to_rotation(const Vec4<T>& q) {
  const T w = q[0], x = q[1], y = q[2], z = q[3];
  const T xx = x * x, yy = y * y, zz = z * z, xy = x * y, xz = x * z, yz = y * z;
  const T wx = w * x, wy = w * y, wz = w * z;
  Mat3<T> R;
  R << T(1) - T(2) * (yy + zz), T(2) * (xy - wz), T(2) * (xz + wy),
       T(2) * (xy + wz), T(1) - T(2) * (xx + zz), T(2) * (yz - wx),
       T(2) * (xz - wy), T(2) * (yz + wx), T(1) - T(2) * (xx + yy);
  return R;
}

/// Unit quaternion [w x y z] with w ≥ 0 of a rotation matrix (Shepperd's method: the
/// largest diagonal term picks the stable branch).
template <typename T>
inline Vec4<T> rotation_to_quaternion(const Mat3<T>& R) {
  using std::sqrt;
  Vec4<T> q;
  const T tr = R(0, 0) + R(1, 1) + R(2, 2);
  if (tr > R(0, 0) && tr > R(1, 1) && tr > R(2, 2)) {
    const T s = sqrt(tr + T(1)) * T(2);
    q << T(0.25) * s, (R(2, 1) - R(1, 2)) / s, (R(0, 2) - R(2, 0)) / s, (R(1, 0) - R(0, 1)) / s;
  } else if (R(0, 0) > R(1, 1) && R(0, 0) > R(2, 2)) {
    const T s = sqrt(T(1) + R(0, 0) - R(1, 1) - R(2, 2)) * T(2);
    q << (R(2, 1) - R(1, 2)) / s, T(0.25) * s, (R(0, 1) + R(1, 0)) / s, (R(0, 2) + R(2, 0)) / s;
  } else if (R(1, 1) > R(2, 2)) {
    const T s = sqrt(T(1) + R(1, 1) - R(0, 0) - R(2, 2)) * T(2);
    q << (R(0, 2) - R(2, 0)) / s, (R(0, 1) + R(1, 0)) / s, T(0.25) * s, (R(1, 2) + R(2, 1)) / s;
  } else {
    const T s = sqrt(T(1) + R(2, 2) - R(0, 0) - R(1, 1)) * T(2);
    q << (R(1, 0) - R(0, 1)) / s, (R(0, 2) + R(2, 0)) / s, (R(1, 2) + R(2, 1)) / s, T(0.25) * s;
  }
  if (q[0] < T(0)) q = -q;
  return q;
}

/// Hamilton product a ⊗ b of quaternions [w x y z].
template <typename T>
inline Vec4<T> quaternion_multiply(const Vec4<T>& a, const Vec4<T>& b) {
  return Vec4<T>(a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
                 a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
                 a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
                 a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]);
}

/// URDF roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll) (docs/design.md#conventions).
template <typename T>
inline Mat3<T> rpy_to_rotation(const Vec3<T>& rpy) {
  using std::cos;
  using std::sin;
  const T cr = cos(rpy[0]), sr = sin(rpy[0]), cp = cos(rpy[1]), sp = sin(rpy[1]);
  const T cy = cos(rpy[2]), sy = sin(rpy[2]);
  Mat3<T> R;
  R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
       sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
       -sp, cp * sr, cp * cr;
  return R;
}

/// Inverse of rpy_to_rotation, with pitch in [−π/2, π/2].
template <typename T>
inline Vec3<T> rotation_to_rpy(const Mat3<T>& R) {
  using std::atan2;
  using std::sqrt;
  const T pitch = atan2(-R(2, 0), sqrt(R(0, 0) * R(0, 0) + R(1, 0) * R(1, 0)));
  return Vec3<T>(atan2(R(2, 1), R(2, 2)), pitch, atan2(R(1, 0), R(0, 0)));
}

/// Rotation by `angle` about the unit vector `axis` (Rodrigues).
template <typename T>
inline Mat3<T> axis_angle_to_rotation(const Vec3<T>& axis, const T& angle) {
  using std::cos;
  using std::sin;
  const T c = cos(angle), s = sin(angle), t = T(1) - c;
  const T x = axis[0], y = axis[1], z = axis[2];
  Mat3<T> R;
  R << t * x * x + c, t * x * y - s * z, t * x * z + s * y,
       t * x * y + s * z, t * y * y + c, t * y * z - s * x,
       t * x * z - s * y, t * y * z + s * x, t * z * z + c;
  return R;
}

/// SO(3) exponential: rotation of the rotation vector φ (angle |φ| about φ/|φ|).
template <typename T>
inline Mat3<T> so3_exp(const Vec3<T>& phi) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T theta2 = phi.squaredNorm();
  T a, b;  // R = I + a φ̂ + b φ̂²
  if (theta2 < T(1e-12)) {  // Taylor series; error O(θ⁴) < 1e-24
    a = T(1) - theta2 / T(6);
    b = T(0.5) - theta2 / T(24);
  } else {
    const T theta = sqrt(theta2);
    a = sin(theta) / theta;
    b = (T(1) - cos(theta)) / theta2;
  }
  const Mat3<T> W = hat(phi);
  return Mat3<T>::Identity() + a * W + b * W * W;
}

/// SO(3) logarithm: the rotation vector φ with |φ| ≤ π and exp(φ) = R.
template <typename T>
inline Vec3<T> so3_log(const Mat3<T>& R) {
  using std::acos;
  using std::sqrt;
  const T cos_theta = (R.trace() - T(1)) / T(2);
  const Vec3<T> w = Vec3<T>(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  if (cos_theta > T(1) - T(1e-10)) {  // near identity: φ ≈ vee(R − Rᵀ)/2 (1 + θ²/6)
    const T s2 = w.squaredNorm() / T(4);
    return w * (T(0.5) * (T(1) + s2 / T(6)));
  }
  if (cos_theta < T(-1) + T(1e-6)) {  // near π: axis from the symmetric part
    const Mat3<T> B = (R + Mat3<T>::Identity()) / T(2);
    int k = 0;
    if (B(1, 1) > B(k, k)) k = 1;
    if (B(2, 2) > B(k, k)) k = 2;
    Vec3<T> axis = B.col(k) / sqrt(B(k, k));
    using std::atan2;
    const T theta = atan2(T(0.5) * w.norm(), cos_theta);  // sin θ = |w|/2 is accurate here
    if (axis.dot(w) < T(0)) axis = -axis;
    return axis.normalized() * theta;
  }
  const T theta = acos(cos_theta);
  const T sin_theta = sqrt(T(1) - cos_theta * cos_theta);
  return w * (theta / (T(2) * sin_theta));
}

/// Right Jacobian inverse of SO(3), J_r⁻¹(φ): maps the body angular velocity to φ̇ for
/// R(t) = R0 exp(φ(t)), i.e. φ̇ = J_r⁻¹(φ) ω (Sola 2017, eq. 144). Used by Munthe-Kaas
/// integration in local coordinates.
template <typename T>
inline Mat3<T> so3_right_jacobian_inverse(const Vec3<T>& phi) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T theta2 = phi.squaredNorm();
  const Mat3<T> W = hat(phi);
  T c;  // J_r⁻¹ = I + ½ φ̂ + c φ̂²
  if (theta2 < T(1e-8)) {
    c = T(1) / T(12) + theta2 / T(720);
  } else {
    const T theta = sqrt(theta2);
    c = (T(1) / theta2) - (T(1) + cos(theta)) / (T(2) * theta * sin(theta));
  }
  return Mat3<T>::Identity() + T(0.5) * W + c * W * W;
}

}  // namespace robodyn
