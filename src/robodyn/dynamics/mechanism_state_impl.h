// Definitions of MechanismState<T>; included by the explicit instantiations in
// mechanism_state.cc and by users who need other scalar types.
#pragma once

#include "robodyn/common/error.h"
#include "robodyn/dynamics/kernels.h"
#include "robodyn/dynamics/mechanism_state.h"
#include "robodyn/model/joint_kinematics.h"

namespace robodyn {

template <typename T>
MechanismState<T>::MechanismState(const Mechanism& mechanism) : mechanism_(&mechanism) {
  const Mechanism& m = mechanism;
  const int nb = m.num_bodies();
  q_.setZero(m.nq());
  v_.setZero(m.nv());
  s_.resize(0);
  inertia_B_.resize(nb);
  for (int b = 0; b < nb; ++b) inertia_B_[b] = m.body(b).inertia.template cast<T>();
  X_PJ_.resize(m.num_joints());
  axis_.resize(m.num_joints());
  S_child_.resize(m.num_joints());
  for (int j = 0; j < m.num_joints(); ++j) {
    X_PJ_[j] = m.joint(j).X_PJ.template cast<T>();
    axis_[j] = m.joint(j).axis.template cast<T>();
    S_child_[j] = m.joint(j).S.template cast<T>();
  }
  axis_k_.assign(m.num_joints(), -1);
  axis_sign_.assign(m.num_joints(), 1.0);
  pj_pure_translation_.assign(m.num_joints(), 0);
  for (int j = 0; j < m.num_joints(); ++j) {
    const Vec3<double>& a = m.joint(j).axis;
    for (int k = 0; k < 3; ++k)
      if (std::abs(std::abs(a[k]) - 1.0) < 1e-15) {
        axis_k_[j] = static_cast<signed char>(k);
        axis_sign_[j] = a[k] > 0 ? 1.0 : -1.0;
      }
    pj_pure_translation_[j] = (m.joint(j).X_PJ.R - Mat3<double>::Identity()).norm() == 0.0;
  }
  body_axis_k_.assign(nb, -1);
  body_axis_sign_.assign(nb, 1.0);
  for (JointId j : m.joints_of_type(JointType::revolute)) {
    body_axis_k_[child_body(j)] = axis_k_[j];
    body_axis_sign_[child_body(j)] = axis_sign_[j];
  }
  gravity_ = m.gravity().template cast<T>();
  X_PB_.resize(nb);
  X_WB_.resize(nb);
  S_W_.setZero(6, m.nv());
  inertia_W_.resize(nb);
  V_WB_.resize(nb);
  bias_W_.resize(nb);
  joint_bias_W_.resize(nb);
  composite_W_.resize(nb);
  set_zero();
}

template <typename T>
void MechanismState<T>::set_q(const Eigen::Ref<const VecX<T>>& q) {
  if (q.size() != q_.size())
    throw Error("configuration has " + std::to_string(q.size()) + " entries; expected nq = " +
                std::to_string(q_.size()));
  q_ = q;
  invalidate();
}

template <typename T>
void MechanismState<T>::set_v(const Eigen::Ref<const VecX<T>>& v) {
  if (v.size() != v_.size())
    throw Error("velocity has " + std::to_string(v.size()) + " entries; expected nv = " +
                std::to_string(v_.size()));
  v_ = v;
  invalidate_velocities();
}

template <typename T>
void MechanismState<T>::set_s(const Eigen::Ref<const VecX<T>>& s) {
  if (s.size() != s_.size())
    throw Error("additional state has " + std::to_string(s.size()) + " entries; expected " +
                std::to_string(s_.size()));
  s_ = s;
}

template <typename T>
void MechanismState<T>::set_zero() {
  for (const Joint& j : mechanism_->joints()) zero_configuration(j, q_.data() + j.q_index);
  v_.setZero();
  s_.setZero();
  invalidate();
}

template <typename T>
void MechanismState<T>::normalize_q() {
  for (const Joint& j : mechanism_->joints()) normalize_configuration(j, q_.data() + j.q_index);
  invalidate();
}

template <typename T>
void MechanismState<T>::update_joint_transforms() {
  if (joints_ok_) return;
  const Mechanism& m = *mechanism_;
  const auto& joints = m.joints();
  // Parent-to-child transforms, one loop per joint type (no per-joint dispatch).
  for (JointId j : m.joints_of_type(JointType::revolute)) {
    Transform<T>& X = X_PB_[child_body(j)];
    X.p = X_PJ_[j].p;
    const T angle = q_[joints[j].q_index];
    const int k = axis_k_[j];
    if (k >= 0) {
      using std::cos;
      using std::sin;
      const T c = cos(angle), s = sin(angle) * T(axis_sign_[j]);
      if (pj_pure_translation_[j]) {
        X.R.setIdentity();
        const int i = (k + 1) % 3, l = (k + 2) % 3;
        X.R(i, i) = c;
        X.R(l, i) = s;
        X.R(i, l) = -s;
        X.R(l, l) = c;
      } else {
        kernels::mul_axis_rotation(X_PJ_[j].R, k, c, s, X.R);
      }
    } else {
      kernels::mul33(X_PJ_[j].R, axis_angle_to_rotation<T>(axis_[j], angle), X.R);
    }
  }
  for (JointId j : m.joints_of_type(JointType::prismatic)) {
    X_PB_[child_body(j)] = Transform<T>(X_PJ_[j].R, X_PJ_[j].p + X_PJ_[j].R * (axis_[j] * q_[joints[j].q_index]));
  }
  for (JointId j : m.joints_of_type(JointType::fixed)) X_PB_[child_body(j)] = X_PJ_[j];
  for (JointType type : {JointType::floating, JointType::planar, JointType::spherical})
    for (JointId j : m.joints_of_type(type))
      X_PB_[child_body(j)] = X_PJ_[j] * joint_transform<T>(joints[j], q_.data() + joints[j].q_index);
  joints_ok_ = true;
  positions_ok_ = false;
}

template <typename T>
void MechanismState<T>::update_positions() {
  if (positions_ok_) return;
  update_joint_transforms();
  const Mechanism& m = *mechanism_;
  const auto& joints = m.joints();
  // 2. World poses in topological order.
  X_WB_[0] = Transform<T>();
  for (int b = 1; b < m.num_bodies(); ++b) {
    const Transform<T>& X_WP = X_WB_[m.parent_body(b)];
    const Transform<T>& X_PB = X_PB_[b];
    Transform<T>& X = X_WB_[b];
    X.p = kernels::mul3(X_WP.R, X_PB.p) + X_WP.p;
    kernels::mul33(X_WP.R, X_PB.R, X.R);
  }
  // 3. Motion subspaces in world.
  for (JointId j : m.joints_of_type(JointType::revolute)) {
    const Transform<T>& X = X_WB_[child_body(j)];
    const int k = axis_k_[j];
    const Vec3<T> w = k >= 0 ? Vec3<T>(X.R.col(k) * T(axis_sign_[j])) : kernels::mul3(X.R, axis_[j]);
    auto col = S_W_.col(joints[j].v_index);
    col.template head<3>() = w;
    col.template tail<3>() = X.p.cross(w);
  }
  for (JointId j : m.joints_of_type(JointType::prismatic)) {
    auto col = S_W_.col(joints[j].v_index);
    col.template head<3>().setZero();
    col.template tail<3>() = X_WB_[child_body(j)].R * axis_[j];
  }
  for (JointType type : {JointType::floating, JointType::planar, JointType::spherical})
    for (JointId j : m.joints_of_type(type)) {
      const Transform<T>& X = X_WB_[child_body(j)];
      for (int k = 0; k < joints[j].nv; ++k) {
        const Vec3<T> w = X.R * S_child_[j].col(k).template head<3>();
        auto col = S_W_.col(joints[j].v_index + k);
        col.template head<3>() = w;
        col.template tail<3>() = X.R * S_child_[j].col(k).template tail<3>() + X.p.cross(w);
      }
    }
  // 4. Inertias in world.
  for (int b = 1; b < m.num_bodies(); ++b)
    kernels::inertia_to_world(inertia_B_[b], X_WB_[b].R, X_WB_[b].p, inertia_W_[b]);
  positions_ok_ = true;
  velocities_ok_ = false;
  composite_ok_ = false;
}

template <typename T>
void MechanismState<T>::update_velocities() {
  if (velocities_ok_ && positions_ok_) return;
  update_positions();
  const Mechanism& m = *mechanism_;
  V_WB_[0] = Motion<T>();
  bias_W_[0] = Motion<T>();
  for (int b = 1; b < m.num_bodies(); ++b) {
    const Joint& j = m.joint(parent_joint(b));
    Vec6<T> vj = Vec6<T>::Zero();
    for (int k = 0; k < j.nv; ++k) vj += S_W_.col(j.v_index + k) * v_[j.v_index + k];
    const Motion<T> Vj(vj);
    V_WB_[b] = V_WB_[m.parent_body(b)] + Vj;
    joint_bias_W_[b] = V_WB_[b].cross(Vj);  // Ṡ v with Ṡ = V ×ₘ S (S fixed in the child)
    bias_W_[b] = bias_W_[m.parent_body(b)] + joint_bias_W_[b];
  }
  velocities_ok_ = true;
}

template <typename T>
void MechanismState<T>::update_composite() {
  if (composite_ok_ && positions_ok_) return;
  update_positions();
  const Mechanism& m = *mechanism_;
  for (int b = 0; b < m.num_bodies(); ++b) composite_W_[b] = inertia_W_[b];
  composite_W_[0] = SpatialInertia<T>();
  for (int b = m.num_bodies() - 1; b > 0; --b) composite_W_[m.parent_body(b)] += composite_W_[b];
  composite_ok_ = true;
}

}  // namespace robodyn
