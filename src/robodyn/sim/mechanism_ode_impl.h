// Definitions of MechanismOde<T> and configuration_derivative; included by the explicit
// instantiations in mechanism_ode.cc and by users who need other scalar types (docs/design.md#generic-scalars).
#pragma once

#include <cmath>
#include <type_traits>

#include "robodyn/common/dual.h"
#include "robodyn/common/error.h"
#include "robodyn/dynamics/forward_dynamics.h"
#include "robodyn/model/joint_kinematics.h"
#include "robodyn/sim/mechanism_ode.h"

namespace robodyn {

template <typename T>
MechanismOde<T>::MechanismOde(const Mechanism& mechanism, const SoftContact* contact, Controller<T>* controller)
    : mechanism_(&mechanism),
      contact_(contact),
      controller_(controller),
      nq_(mechanism.nq()),
      nv_(mechanism.nv()),
      ns_(contact ? contact->num_states() : 0),
      state_(mechanism),
      result_(mechanism),
      tau_(VecX<T>::Zero(mechanism.nv())),
      wrenches_(mechanism.num_bodies()) {
  if (contact && &contact->mechanism() != &mechanism)
    throw Error("MechanismOde: the soft contact was set up for another mechanism");
  if constexpr (!std::is_same_v<T, double>)
    if (contact && !contact->shapes().empty())
      throw Error("MechanismOde: contact with collision shapes is evaluated in double only ('" + mechanism.name() + "')");
  state_.resize_s(ns_);
  for (const Joint& j : mechanism.joints()) {
    if (j.type == JointType::revolute || j.type == JointType::prismatic) one_dof_joints_.push_back(parent_joint(j.child));
    else if (j.type == JointType::floating) quaternion_joints_.push_back(parent_joint(j.child));
    else if (j.type != JointType::fixed) other_joints_.push_back(parent_joint(j.child));
  }
  if (num_loop_constraints(mechanism) > 0) {  // loop joints or mimic couplings
    if constexpr (std::is_same_v<T, double> || std::is_same_v<T, Dual>)
      loops_ = std::make_unique<ConstrainedDynamicsWorkspace<T>>(mechanism);
    else
      throw Error("MechanismOde: '" + mechanism.name() + "' has loop joints or mimic joints; their dynamics are built for double and Dual");
  }
}

template <typename T>
void MechanismOde<T>::set_state(const VecX<T>& x) {
  state_.mutable_q() = x.head(nq_);
  state_.mutable_v() = x.segment(nq_, nv_);
  state_.mutable_s() = x.tail(ns_);
}

template <typename T>
void MechanismOde<T>::get_state(VecX<T>& x) const {
  x.head(nq_) = state_.q();
  x.segment(nq_, nv_) = state_.v();
  x.tail(ns_) = state_.s();
}

template <typename T>
bool MechanismOde<T>::derivatives(double t, const VecX<T>& x, VecX<T>& xdot) {
  ++evaluations_;
  set_state(x);
  tau_.setZero();
  bool ok = true;
  if (controller_) {
    controller_->compute(t, state_, tau_);
    ok = accept_torque(t);
  }
  for (Force<T>& w : wrenches_) w = Force<T>();
  contacts_ = 0;
  if (contact_) contacts_ = contact_->compute(state_, std::span<Force<T>>(wrenches_), xdot.tail(ns_));
  bool constrained = false;
  if constexpr (std::is_same_v<T, double> || std::is_same_v<T, Dual>) {
    if (loops_) {
      constrained_forward_dynamics(state_, result_, tau_, *loops_, loop_options_, ExternalWrenches<T>(wrenches_));
      constrained = true;
    }
  }
  if (!constrained) forward_dynamics_aba(state_, result_, tau_, ExternalWrenches<T>(wrenches_));
  xdot.segment(nq_, nv_) = result_.vdot;
  // q̇, grouped by joint type (no per-joint dispatch for the common one-coordinate joints).
  const VecX<T>& q = state_.q();
  const VecX<T>& v = state_.v();
  for (JointId j : one_dof_joints_) {
    const Joint& joint = mechanism_->joints()[j];
    xdot[joint.q_index] = v[joint.v_index];
  }
  for (JointId j : quaternion_joints_) {
    const Joint& joint = mechanism_->joints()[j];
    velocity_to_configuration_derivative(joint, q.data() + joint.q_index, v.data() + joint.v_index,
                                         xdot.data() + joint.q_index);
  }
  for (JointId j : other_joints_) {
    const Joint& joint = mechanism_->joints()[j];
    velocity_to_configuration_derivative(joint, q.data() + joint.q_index, v.data() + joint.v_index,
                                         xdot.data() + joint.q_index);
  }
  return ok && !(controller_ && controller_->failed());
}

// The plant's actuators take no non-finite torque: a huge finite gain (kp = 1e300 in an LCM
// command or in Python PD gains) gives ±inf or NaN, which passes every effort limit (NaN compares
// false) and would surface one step later as a "diverged" state blamed on the step size. The
// first such τ is kept for the status message; the entry is zeroed so the rest of this
// evaluation stays finite, and the false return ends the step (simulate reports it).
template <typename T>
bool MechanismOde<T>::accept_torque(double t) {
  bool ok = true;
  for (int i = 0; i < nv_; ++i) {
    const double value = value_of(tau_[i]);
    if (std::isfinite(value)) continue;
    if (bad_torque_index_ < 0) {
      bad_torque_index_ = i;
      bad_torque_value_ = value;
      bad_torque_time_ = t;
    }
    tau_[i] = T(0.0);
    ok = false;
  }
  return ok;
}

template <typename T>
void configuration_derivative(const Mechanism& mechanism, const VecX<T>& q, const VecX<T>& v, VecX<T>& qdot) {
  for (const Joint& j : mechanism.joints())
    velocity_to_configuration_derivative(j, q.data() + j.q_index, v.data() + j.v_index, qdot.data() + j.q_index);
}

}  // namespace robodyn
