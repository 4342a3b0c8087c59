// MechanismState<T>: the coordinates q, v, s of a Mechanism and the kinematic caches the
// algorithms share (docs/design.md#model-state-and-result). Caches are computed by stage on first use after q or v
// change; nothing is ever silently stale:
//   joints      parent-to-child transforms X_λ(b)b (used by the body-frame RNEA)
//   positions   body poses X_WB, motion subspaces S_W (6 × nv) and inertias in world
//   velocities  body twists V_WB and velocity-product accelerations in world
//   composite   composite-rigid-body inertias in world
// World-frame quantities are expressed in world coordinates about the world origin (RBD.jl's
// convention): twists and spatial accelerations then add along the tree without transforms.
// The model parameters (inertias, joint poses) are copied as T, so a user can differentiate
// with respect to them too.
#pragma once

#include <random>
#include <vector>

#include "robodyn/model/mechanism.h"

namespace robodyn {

template <typename T>
class MechanismState {
 public:
  explicit MechanismState(const Mechanism& mechanism);

  const Mechanism& mechanism() const { return *mechanism_; }
  int nq() const { return mechanism_->nq(); }
  int nv() const { return mechanism_->nv(); }

  // --- coordinates -------------------------------------------------------------------
  const VecX<T>& q() const { return q_; }
  const VecX<T>& v() const { return v_; }
  const VecX<T>& s() const { return s_; }  ///< additional state (contact friction states)
  /// Size-checked setters (robodyn::Error on a wrong size); they invalidate the caches.
  void set_q(const Eigen::Ref<const VecX<T>>& q);
  void set_v(const Eigen::Ref<const VecX<T>>& v);
  void set_s(const Eigen::Ref<const VecX<T>>& s);
  /// Write access in place; marks the dependent caches stale.
  VecX<T>& mutable_q() { invalidate(); return q_; }
  VecX<T>& mutable_v() { invalidate_velocities(); return v_; }
  VecX<T>& mutable_s() { return s_; }
  /// Resizes the additional state (done once when contact points are set up).
  void resize_s(int ns) { s_.setZero(ns); }
  /// q = zero configuration (identity quaternions), v = 0, s = 0.
  void set_zero();
  /// Normalizes quaternions in q.
  void normalize_q();
  /// Marks every cache stale (RBD.jl's setdirty!).
  void invalidate() { joints_ok_ = positions_ok_ = velocities_ok_ = composite_ok_ = false; }
  void invalidate_velocities() { velocities_ok_ = false; }

  // --- cached kinematics (computed on demand) ---------------------------------------
  const Transform<T>& X_WB(BodyId b) { update_positions(); return X_WB_[b]; }
  /// Pose of body b in its parent body's frame, X_λ(b)b = X_PJ X_J(q).
  const Transform<T>& X_parent_child(BodyId b) { update_joint_transforms(); return X_PB_[b]; }
  /// Motion subspace of body b's joint in the body's own frame (first nv columns).
  const Mat6<T>& S_child(BodyId b) const { return S_child_[parent_joint(b)]; }
  /// For a revolute joint about ±e_k of its frame: k (else −1) and the sign, per body.
  int revolute_axis(BodyId b) const { return body_axis_k_[b]; }
  double revolute_axis_sign(BodyId b) const { return body_axis_sign_[b]; }
  /// Motion subspaces of all joints in world, one column per velocity coordinate.
  const Mat6X<T>& S_W() { update_positions(); return S_W_; }
  const SpatialInertia<T>& inertia_W(BodyId b) { update_positions(); return inertia_W_[b]; }
  /// Twist of body b w.r.t. the world, in world coordinates.
  const Motion<T>& V_WB(BodyId b) { update_velocities(); return V_WB_[b]; }
  /// Velocity-product (bias) acceleration of body b, J̇v in world: with v̇ = 0 and no gravity.
  const Motion<T>& bias_acceleration_W(BodyId b) { update_velocities(); return bias_W_[b]; }
  /// Velocity-product acceleration of joint b alone, V_WB ×ₘ (S_W v_joint).
  const Motion<T>& joint_bias_W(BodyId b) { update_velocities(); return joint_bias_W_[b]; }
  /// Inertia of the subtree rooted at body b, in world.
  const SpatialInertia<T>& composite_inertia_W(BodyId b) { update_composite(); return composite_W_[b]; }

  // Whole arrays (index = BodyId), updated once per call: for algorithms' inner loops.
  const std::vector<Transform<T>>& parent_child_transforms() { update_joint_transforms(); return X_PB_; }
  const std::vector<Transform<T>>& world_transforms() { update_positions(); return X_WB_; }
  const std::vector<SpatialInertia<T>>& world_inertias() { update_positions(); return inertia_W_; }
  const std::vector<SpatialInertia<T>>& composite_inertias() { update_composite(); return composite_W_; }
  const std::vector<Motion<T>>& world_twists() { update_velocities(); return V_WB_; }
  const std::vector<Motion<T>>& joint_biases() { update_velocities(); return joint_bias_W_; }

  void update_joint_transforms();
  void update_positions();
  void update_velocities();
  void update_composite();

  /// Model parameters as T (body inertias in body frames, joint poses in parents).
  const SpatialInertia<T>& body_inertia(BodyId b) const { return inertia_B_[b]; }
  const Transform<T>& X_PJ(JointId j) const { return X_PJ_[j]; }
  const Vec3<T>& gravity() const { return gravity_; }

 private:
  const Mechanism* mechanism_;
  VecX<T> q_, v_, s_;
  bool joints_ok_ = false, positions_ok_ = false, velocities_ok_ = false, composite_ok_ = false;

  // parameters
  std::vector<SpatialInertia<T>> inertia_B_;
  std::vector<Transform<T>> X_PJ_;
  std::vector<Vec3<T>> axis_;  // per joint (revolute/prismatic axis)
  // Revolute joints about ±x, ±y, ±z: coordinate axis k (−1 if general) and the sign; and
  // whether the joint frame is only translated from the parent (R_PJ = 1, most URDFs).
  std::vector<signed char> axis_k_, pj_pure_translation_;
  std::vector<double> axis_sign_;
  std::vector<int> body_axis_k_;
  std::vector<double> body_axis_sign_;
  std::vector<Mat6<T>> S_child_;  // per joint, first nv columns
  Vec3<T> gravity_;

  // caches
  std::vector<Transform<T>> X_PB_;
  std::vector<Transform<T>> X_WB_;
  Mat6X<T> S_W_;
  std::vector<SpatialInertia<T>> inertia_W_;
  std::vector<Motion<T>> V_WB_, bias_W_, joint_bias_W_;
  std::vector<SpatialInertia<T>> composite_W_;
};

/// A random state as RigidBodyDynamics.jl's rand!: random configuration (joint_kinematics.h)
/// and velocities uniform in [0, 1).
template <typename Rng>
void set_random_state(MechanismState<double>& state, Rng& rng);

extern template class MechanismState<double>;
extern template class MechanismState<Dual>;

}  // namespace robodyn

#include "robodyn/dynamics/mechanism_state_random.h"
