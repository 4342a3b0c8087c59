#include "robodyn/dynamics/world_aligned_jacobian.h"

#include "robodyn/common/error.h"
#include "robodyn/dynamics/kernels.h"
#include "robodyn/model/joint_kinematics.h"

namespace robodyn {
namespace {

template <typename T>
inline Vec3<T> cross3(const Vec3<T>& a, const Vec3<T>& b) {  // written out: Eigen's stays a call at -O2
  return Vec3<T>(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
}

// X_λ(b)b = X_PJ X_J(q) of one joint, as MechanismState::update_joint_transforms computes it
// for all joints at once.
template <typename T>
void parent_child_transform(const MechanismState<T>& state, BodyId b, Mat3<T>& R, Vec3<T>& p) {
  const Joint& joint = state.mechanism().joint(parent_joint(b));
  const Transform<T>& X_PJ = state.X_PJ(parent_joint(b));
  const T* q = state.q().data() + joint.q_index;
  switch (joint.type) {
    case JointType::revolute: {
      p = X_PJ.p;
      const int k = state.revolute_axis(b);
      if (k >= 0) {
        using std::cos;
        using std::sin;
        kernels::mul_axis_rotation(X_PJ.R, k, T(cos(q[0])), T(sin(q[0]) * T(state.revolute_axis_sign(b))), R);
      } else {
        kernels::mul33(X_PJ.R, axis_angle_to_rotation<T>(joint.axis.template cast<T>(), q[0]), R);
      }
      return;
    }
    case JointType::prismatic:
      R = X_PJ.R;
      p = X_PJ.p + kernels::mul3(X_PJ.R, Vec3<T>(joint.axis.template cast<T>() * q[0]));
      return;
    case JointType::fixed:
      R = X_PJ.R;
      p = X_PJ.p;
      return;
    default: {
      const Transform<T> X = X_PJ * joint_transform<T>(joint, q);
      R = X.R;
      p = X.p;
    }
  }
}

// Walk from the body to the root. (R, r) is the pose of the point frame P
// (origin p_B, the body's axes) in the current body's frame; each supporting joint's columns
// are written in P's axes, about P's origin, and rotated to world axes once the walk has
// reached the world and (R, r) = X_WP.
template <typename T>
void jacobian_along_path(MechanismState<T>& state, BodyId body, const Vec3<T>& p_B, Mat6X<T>& J) {
  const Mechanism& m = state.mechanism();
  Mat3<T> R = Mat3<T>::Identity(), R_step;
  Vec3<T> r = p_B, p_step;
  for (BodyId b = body; b > 0; b = m.parent_body(b)) {
    const int nv = m.body_nv()[b], v0 = m.body_v_index()[b];
    const Mat6<T>& S = state.S_child(b);
    for (int k = 0; k < nv; ++k) {
      const Vec3<T> w = S.col(k).template head<3>();
      const Vec3<T> v = Vec3<T>(S.col(k).template tail<3>()) + cross3(w, r);
      J.col(v0 + k).template head<3>() = kernels::mul3t(R, w);
      J.col(v0 + k).template tail<3>() = kernels::mul3t(R, v);
    }
    parent_child_transform(state, b, R_step, p_step);
    r = kernels::mul3(R_step, r) + p_step;
    Mat3<T> R_next;
    kernels::mul33(R_step, R, R_next);
    R = R_next;
  }
  for (BodyId b = body; b > 0; b = m.parent_body(b)) {
    const int nv = m.body_nv()[b], v0 = m.body_v_index()[b];
    for (int k = 0; k < nv; ++k) {
      J.col(v0 + k).template head<3>() = kernels::mul3(R, Vec3<T>(J.col(v0 + k).template head<3>()));
      J.col(v0 + k).template tail<3>() = kernels::mul3(R, Vec3<T>(J.col(v0 + k).template tail<3>()));
    }
  }
}

}  // namespace

template <typename T>
void world_aligned_jacobian(MechanismState<T>& state, BodyId body,
                            const std::type_identity_t<Vec3<T>>& p_B, Mat6X<T>& J) {
  const Mechanism& m = state.mechanism();
  if (body < 0 || body >= m.num_bodies())
    throw Error("world_aligned_jacobian: body " + std::to_string(body) + " out of range [0, " +
                std::to_string(m.num_bodies()) + ")");
  if (J.cols() != m.nv()) J.resize(6, m.nv());
  J.setZero();
  jacobian_along_path(state, body, p_B, J);
}

template void world_aligned_jacobian(MechanismState<double>&, BodyId, const Vec3<double>&,
                                     Mat6X<double>&);
template void world_aligned_jacobian(MechanismState<Dual>&, BodyId, const Vec3<Dual>&,
                                     Mat6X<Dual>&);

}  // namespace robodyn
