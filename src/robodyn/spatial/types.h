// Fixed-size Eigen aliases and the 3-D cross-product matrix used throughout robodyn.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "robodyn/common/dual.h"

namespace robodyn {

template <typename T> using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T> using Vec4 = Eigen::Matrix<T, 4, 1>;
template <typename T> using Vec6 = Eigen::Matrix<T, 6, 1>;
template <typename T> using Mat3 = Eigen::Matrix<T, 3, 3>;
template <typename T> using Mat6 = Eigen::Matrix<T, 6, 6>;
template <typename T> using VecX = Eigen::Matrix<T, Eigen::Dynamic, 1>;
template <typename T> using MatX = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
/// 6×n matrix of spatial column vectors (Jacobians, motion subspaces): [angular; linear].
template <typename T> using Mat6X = Eigen::Matrix<T, 6, Eigen::Dynamic>;

/// hat(w) * x == w.cross(x).
template <typename T>
inline Mat3<T> hat(const Vec3<T>& w) {
  Mat3<T> m;
  m << T(0), -w.z(), w.y(), w.z(), T(0), -w.x(), -w.y(), w.x(), T(0);
  return m;
}

/// Inverse of hat for a skew-symmetric matrix (uses the skew part of any matrix).
template <typename T>
inline Vec3<T> vee(const Mat3<T>& m) {
  return Vec3<T>(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1)) * T(0.5);
}

}  // namespace robodyn
