// Rigid transforms X_AB = (R_AB, p_AB): the pose of frame B in frame A, so that a point
// with coordinates p_B in B has coordinates p_A = R_AB p_B + p_AB in A.
// Reference: Featherstone, "Rigid Body Dynamics Algorithms" (2008), §2.8 (Plücker
// transforms, kept here as rotation + translation and never formed as 6×6 in hot loops).
#pragma once

#include "robodyn/spatial/frame_tag.h"
#include "robodyn/spatial/rotation.h"

namespace robodyn {

template <typename T>
struct Transform {
  Mat3<T> R = Mat3<T>::Identity();  ///< rotation of B's axes in A
  Vec3<T> p = Vec3<T>::Zero();      ///< position of B's origin in A [m]
  [[no_unique_address]] FrameTag from;  ///< B: coordinates this maps from
  [[no_unique_address]] SecondFrameTag to;  ///< A: coordinates this maps to

  Transform() = default;
  Transform(const Mat3<T>& rotation, const Vec3<T>& translation) : R(rotation), p(translation) {}
  static Transform identity() { return Transform(); }

  /// X_AC = X_AB * X_BC.
  Transform operator*(const Transform& other) const {
    ROBODYN_FRAME_CHECK(from, other.to);
    Transform out(R * other.R, R * other.p + p);
    out.from = other.from;
    out.to = to;
    return out;
  }
  /// X_BA.
  Transform inverse() const {
    Transform out(R.transpose(), -(R.transpose() * p));
    out.from = to;
    out.to = from;
    return out;
  }
  Vec3<T> transform_point(const Vec3<T>& p_B) const { return R * p_B + p; }
  Vec3<T> transform_vector(const Vec3<T>& v_B) const { return R * v_B; }
  /// Homogeneous 4×4 matrix [R p; 0 1].
  Eigen::Matrix<T, 4, 4> matrix() const {
    Eigen::Matrix<T, 4, 4> m = Eigen::Matrix<T, 4, 4>::Identity();
    m.template topLeftCorner<3, 3>() = R;
    m.template topRightCorner<3, 1>() = p;
    return m;
  }
  template <typename U>
  Transform<U> cast() const {
    return Transform<U>(R.template cast<U>(), p.template cast<U>());
  }
};

}  // namespace robodyn
