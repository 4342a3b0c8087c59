#include "robodyn/control/standing_controller.h"

#include "robodyn/common/error.h"
#include "robodyn/dynamics/momentum.h"

namespace robodyn::control {

StandingController::StandingController(const Mechanism& m, const std::vector<ContactPoint>& points,
                                       MechanismState<double>& nominal, StandingControllerOptions options)
    : options_(std::move(options)), controller_(m, options_.momentum), pelvis_(m.find_body(options_.pelvis)) {
  if (&nominal.mechanism() != &m) throw Error("StandingController: the nominal state belongs to another mechanism");
  if (m.num_joints() == 0 || m.joint(0).type != JointType::floating)
    throw Error("StandingController: '" + m.name() + "' needs a floating root joint");
  std::vector<BodyId> feet;
  for (const std::string& name : options_.feet) feet.push_back(m.find_body(name));

  // Bodies on a pelvis-to-foot path: their joints carry the stance, not a posture task.
  std::vector<bool> on_foot_path(m.num_bodies(), false);
  for (BodyId foot : feet)
    for (BodyId b = foot; b > 0 && b != pelvis_; b = m.parent_body(b)) on_foot_path[b] = true;

  int used_points = 0;
  for (const ContactPoint& p : points) {
    bool on_foot = false;
    for (BodyId foot : feet) on_foot = on_foot || p.body == foot;
    if (!on_foot) continue;
    ContactSupport c;
    c.name = p.name;
    c.body = p.body;
    c.p_B = p.p_B;
    c.mu = options_.mu;
    c.max_normal_force = options_.max_normal_force;
    c.force_weight = options_.force_weight;
    controller_.add_contact(c);
    ++used_points;
  }
  if (used_points == 0) throw Error("StandingController: none of the contact points lies on the feet");

  momentum_task_ = std::make_shared<LinearMomentumRateTask>(m);
  controller_.add_task(momentum_task_, options_.com_weight);
  pelvis_task_ = std::make_shared<AngularAccelerationTask>(m, pelvis_);
  controller_.add_task(pelvis_task_);
  for (BodyId foot : feet) controller_.add_task(std::make_shared<SpatialAccelerationTask>(m, foot));
  for (JointId j = 0; j < m.num_joints(); ++j) {
    const Joint& joint = m.joint(j);
    if (joint.nv != 1 || joint.nq != 1 || on_foot_path[joint.child]) continue;
    auto task = std::make_shared<JointAccelerationTask>(m, j);
    controller_.add_task(task);
    posture_tasks_.push_back(task);
    posture_joints_.push_back(j);
  }

  q_ref_ = nominal.q();
  com_target_ = center_of_mass(nominal) + options_.com_offset;
  pelvis_target_ = nominal.X_WB(pelvis_).R;
  controller_.finalize();
}

void StandingController::compute(double t, MechanismState<double>& state, VecX<double>& tau) {
  const double mass = controller_.context().mass;
  const Vec3<double> c = center_of_mass(state), cdot = center_of_mass_velocity(state);
  momentum_task_->set_desired(mass * pd(options_.com, Vec3<double>(com_target_ - c), Vec3<double>(-cdot)));
  pelvis_task_->set_desired(
      orientation_pd(options_.pelvis_orientation, state.X_WB(pelvis_).R, pelvis_target_, state.V_WB(pelvis_).ang));
  const Mechanism& m = state.mechanism();
  for (std::size_t k = 0; k < posture_tasks_.size(); ++k) {
    const Joint& joint = m.joint(posture_joints_[k]);
    const double error = q_ref_[joint.q_index] - state.q()[joint.q_index];
    posture_tasks_[k]->set_desired(pd(options_.posture, error, -state.v()[joint.v_index]));
  }
  controller_.compute(t, state, tau);
}

}  // namespace robodyn::control
