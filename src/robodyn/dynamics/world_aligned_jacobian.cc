#include "robodyn/dynamics/world_aligned_jacobian.h"

#include <algorithm>
#include <cstring>

#include "robodyn/common/error.h"
#include "robodyn/dynamics/kernels.h"
#include "robodyn/model/joint_kinematics.h"

namespace robodyn {
namespace {

template <typename T>
inline Vec3<T> cross3(const Vec3<T>& a, const Vec3<T>& b) {  // written out: Eigen's stays a call at -O2
  return Vec3<T>(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
}

// Most URDF joint frames are only translated from their parent (rpy = 0); then the parent's
// world rotation needs no product with R_PJ. Tested on the model's double values (bitwise,
// which costs a few instructions where an element loop cost ~80 per joint; a −0 entry only
// takes the general product), so the answer is the same for every scalar type.
inline bool is_identity(const Mat3<double>& R) {
  static constexpr double kIdentity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  return std::memcmp(R.data(), kIdentity, sizeof kIdentity) == 0;
}

// X_Wb = X_Wλ X_PJ X_J(q) for body b from its parent's world pose (R, p, updated in place),
// and the columns of b's joint in world axes about the world origin ([ω; v_O]: the velocity
// of the body-fixed point at the world origin). For a revolute joint about ±e_k of its
// frame (almost every joint), ω is ± a column of R and X_J mixes two columns of R only; a
// floating joint's S is the identity, so its columns are R's columns.
template <typename T>
void descend(const MechanismState<T>& state, BodyId b, Mat3<T>& R, Vec3<T>& p, Mat6X<T>& J) {
  const Mechanism& m = state.mechanism();
  const Joint& joint = m.joint(parent_joint(b));
  const Transform<T>& X_PJ = state.X_PJ(parent_joint(b));
  const T* q = state.q().data() + joint.q_index;
  const int v0 = joint.v_index;
  p += kernels::mul3(R, X_PJ.p);
  if (!is_identity(joint.X_PJ.R)) {
    Mat3<T> R_J;  // R_Wλ R_PJ: the joint frame's axes in world
    kernels::mul33(R, X_PJ.R, R_J);
    R = R_J;
  }
  const int k = state.revolute_axis(b);  // −1 unless a revolute joint about ±e_k
  if (k >= 0) {
    using std::cos;
    using std::sin;
    const T sign(state.revolute_axis_sign(b)), c = cos(q[0]), s = sin(q[0]) * sign;
    const int i = k == 2 ? 0 : k + 1, l = k == 0 ? 2 : k - 1;  // (k, i, l) cyclic
    const Vec3<T> ci = R.col(i), cl = R.col(l);
    R.col(i) = ci * c + cl * s;
    R.col(l) = cl * c - ci * s;
    const Vec3<T> w = R.col(k) * sign;
    J.col(v0).template head<3>() = w;
    J.col(v0).template tail<3>() = cross3(p, w);
    return;
  }
  switch (joint.type) {
    case JointType::revolute: {
      Mat3<T> R_next;
      kernels::mul33(R, axis_angle_to_rotation<T>(joint.axis.template cast<T>(), q[0]), R_next);
      R = R_next;
      break;
    }
    case JointType::prismatic:
      p += kernels::mul3(R, Vec3<T>(joint.axis.template cast<T>() * q[0]));
      break;
    case JointType::fixed:
      break;
    default: {
      const Transform<T> X_J = joint_transform<T>(joint, q);
      p += kernels::mul3(R, X_J.p);
      Mat3<T> R_next;
      kernels::mul33(R, X_J.R, R_next);
      R = R_next;
    }
  }
  if (joint.type == JointType::floating) {
    for (int c = 0; c < 3; ++c) {
      const Vec3<T> w = R.col(c);
      J.col(v0 + c).template head<3>() = w;
      J.col(v0 + c).template tail<3>() = cross3(p, w);
      J.col(v0 + 3 + c).template tail<3>() = w;  // its angular half stays zero
    }
    return;
  }
  const Mat6<T>& S = state.S_child(b);
  for (int c = 0; c < joint.nv; ++c) {
    const Vec3<T> w = kernels::mul3(R, Vec3<T>(S.col(c).template head<3>()));
    J.col(v0 + c).template head<3>() = w;
    J.col(v0 + c).template tail<3>() = kernels::mul3(R, Vec3<T>(S.col(c).template tail<3>())) + cross3(p, w);
  }
}

// The path is walked from the root down, so each joint's world pose is one product away
// from its parent's, but the tree stores parents only: the path's bodies are collected
// (from the body up) in a fixed buffer, a segment of kSegment at a time for deeper paths,
// which keeps the function allocation-free for any depth.
constexpr int kSegment = 64;

template <typename T>
void jacobian_along_path(const MechanismState<T>& state, BodyId body, const Vec3<T>& p_B, Mat6X<T>& J) {
  const Mechanism& m = state.mechanism();
  int depth = 0;
  for (BodyId b = body; b > 0; b = m.parent_body(b)) ++depth;
  Mat3<T> R = Mat3<T>::Identity();
  Vec3<T> p = Vec3<T>::Zero();
  BodyId segment[kSegment];
  for (int end = depth; end > 0;) {  // bodies at distance [start, end) from `body`
    const int start = std::max(0, end - kSegment);
    BodyId b = body;
    for (int i = 0; i < start; ++i) b = m.parent_body(b);
    for (int i = start; i < end; ++i, b = m.parent_body(b)) segment[i - start] = b;
    for (int i = end - start - 1; i >= 0; --i) descend(state, segment[i], R, p, J);
    end = start;
  }
  // Shift every column from the world origin to the point: v_P = v_O + ω × p_P.
  const Vec3<T> p_P = kernels::mul3(R, p_B) + p;
  for (BodyId b = body; b > 0; b = m.parent_body(b)) {
    const int nv = m.body_nv()[b], v0 = m.body_v_index()[b];
    for (int c = 0; c < nv; ++c) {
      const Vec3<T> w = J.col(v0 + c).template head<3>();
      J.col(v0 + c).template tail<3>() += cross3(w, p_P);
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
