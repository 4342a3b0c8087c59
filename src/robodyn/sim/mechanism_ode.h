// MechanismOde<T>: the ODE of a mechanism with soft contact and a controller, on the stacked
// state x = [q; v; s] (sizes nq, nv, ns): ẋ = [q̇(q, v); v̇; ṡ] with v̇ from the articulated-
// body algorithm under the controller's τ and the contact wrenches (RigidBodySim.jl's
// Dynamics, RBD.jl's dynamics!). A mechanism with loop joints goes through the constrained
// dynamics instead (loop_constraints.h; Baumgarte-stabilized by default, loop_options()).
// No allocation per evaluation.
#pragma once

#include <memory>
#include <vector>

#include "robodyn/contact/soft_contact.h"
#include "robodyn/dynamics/dynamics_result.h"
#include "robodyn/dynamics/loop_constraints.h"
#include "robodyn/sim/controller.h"

namespace robodyn {

template <typename T>
class MechanismOde {
 public:
  /// `contact` and `controller` may be null (no contact / zero torque); both must outlive
  /// this object. The state's s is sized for the contact's friction states.
  MechanismOde(const Mechanism& mechanism, const SoftContact* contact, Controller<T>* controller);

  const Mechanism& mechanism() const { return *mechanism_; }
  int nq() const { return nq_; }
  int nv() const { return nv_; }
  int ns() const { return ns_; }
  int nx() const { return nq_ + nv_ + ns_; }
  const SoftContact* contact() const { return contact_; }
  Controller<T>* controller() const { return controller_; }

  /// The working state (holds the last evaluated x).
  MechanismState<T>& state() { return state_; }
  /// state ← x, and x ← state.
  void set_state(const VecX<T>& x);
  void get_state(VecX<T>& x) const;

  /// xdot ← f(t, x). Returns false if the controller reported a failure or asked for a
  /// non-finite torque (rejected, non_finite_torque_index()).
  bool derivatives(double t, const VecX<T>& x, VecX<T>& xdot);
  /// The τ and contact wrenches of the last evaluation.
  const VecX<T>& tau() const { return tau_; }
  const std::vector<Force<T>>& contact_wrenches() const { return wrenches_; }
  int contacts_in_last_evaluation() const { return contacts_; }
  /// Loop joints (double and Dual only): the constrained-dynamics options and the workspace
  /// of the last evaluation (λ, K, k; null without loop joints).
  LoopConstraintOptions& loop_options() { return loop_options_; }
  const ConstrainedDynamicsWorkspace<T>* loop_workspace() const { return loops_.get(); }
  long evaluations() const { return evaluations_; }
  /// The first non-finite torque the controller asked for (rejected: derivatives() returned
  /// false): its v index (-1: none yet), value and time.
  int non_finite_torque_index() const { return bad_torque_index_; }
  double non_finite_torque_value() const { return bad_torque_value_; }
  double non_finite_torque_time() const { return bad_torque_time_; }

 private:
  const Mechanism* mechanism_;
  const SoftContact* contact_;
  Controller<T>* controller_;
  int nq_, nv_, ns_;
  MechanismState<T> state_;
  DynamicsResult<T> result_;
  VecX<T> tau_;
  std::vector<Force<T>> wrenches_;
  std::vector<JointId> one_dof_joints_, quaternion_joints_, other_joints_;
  std::unique_ptr<ConstrainedDynamicsWorkspace<T>> loops_;
  LoopConstraintOptions loop_options_;
  int contacts_ = 0;
  long evaluations_ = 0;
  int bad_torque_index_ = -1;
  double bad_torque_value_ = 0.0, bad_torque_time_ = 0.0;

  bool accept_torque(double t);
};

/// q̇ (nq) from q and v for every joint of `mechanism` (joint_kinematics.h's map).
template <typename T>
void configuration_derivative(const Mechanism& mechanism, const VecX<T>& q, const VecX<T>& v, VecX<T>& qdot);

extern template class MechanismOde<double>;
extern template class MechanismOde<Dual>;

}  // namespace robodyn
