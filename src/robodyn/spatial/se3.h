// The SE(3) exponential and logarithm with twists ξ = [ω; v] ([angular; linear]).
// Reference: Murray, Li & Sastry (1994), §2.3.2 (Prop. 2.9) and Barfoot, "State Estimation
// for Robotics" (2017), §7.1.3 (the left Jacobian J of SO(3) used for the translation).
#pragma once

#include <Eigen/LU>

#include "robodyn/spatial/transform.h"

namespace robodyn {

/// Left Jacobian of SO(3): J(φ) = I + (1 − cos θ)/θ² φ̂ + (θ − sin θ)/θ³ φ̂².
template <typename T>
inline Mat3<T> so3_left_jacobian(const Vec3<T>& phi) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T theta2 = phi.squaredNorm();
  T a, b;
  if (theta2 < T(1e-10)) {
    a = T(0.5) - theta2 / T(24);
    b = T(1) / T(6) - theta2 / T(120);
  } else {
    const T theta = sqrt(theta2);
    a = (T(1) - cos(theta)) / theta2;
    b = (theta - sin(theta)) / (theta2 * theta);
  }
  const Mat3<T> W = hat(phi);
  return Mat3<T>::Identity() + a * W + b * W * W;
}

/// exp([ω; v]) = (exp(ω̂), J(ω) v).
template <typename T>
inline Transform<T> se3_exp(const Vec6<T>& xi) {
  const Vec3<T> w = xi.template head<3>();
  return Transform<T>(so3_exp(w), so3_left_jacobian(w) * xi.template tail<3>());
}

/// log(X) = [φ; J(φ)⁻¹ p], |φ| ≤ π.
template <typename T>
inline Vec6<T> se3_log(const Transform<T>& X) {
  const Vec3<T> phi = so3_log(X.R);
  Vec6<T> xi;
  xi << phi, so3_left_jacobian(phi).inverse() * X.p;
  return xi;
}

}  // namespace robodyn
