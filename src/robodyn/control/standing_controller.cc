#include "robodyn/control/standing_controller.h"

#include <cmath>

#include "robodyn/common/error.h"
#include "robodyn/dynamics/momentum.h"

namespace robodyn::control {

StandingController::StandingController(const Mechanism& m, const std::vector<ContactPoint>& points,
                                       MechanismState<double>& nominal, StandingControllerOptions options)
    : options_(std::move(options)), controller_(m, options_.momentum), pelvis_(m.find_body(options_.pelvis)) {
  if (&nominal.mechanism() != &m) throw Error("StandingController: the nominal state belongs to another mechanism");
  if (!m.floating_base())
    throw Error("StandingController: '" + m.name() + "' needs a floating root joint");
  std::vector<BodyId> feet;
  for (const std::string& name : options_.feet) feet.push_back(m.find_body(name));

  // Bodies on a pelvis-to-foot path: their joints carry the stance, not a posture task.
  std::vector<bool> on_foot_path(m.num_bodies(), false);
  for (BodyId foot : feet)
    for (BodyId b = foot; b > 0 && b != pelvis_; b = m.parent_body(b)) on_foot_path[b] = true;
  add_contacts(m, points, feet);

  const double mass = m.total_mass();
  // The momentum task's error is in N; its weight is given per (m/s²)².
  momentum_task_ = std::make_shared<LinearMomentumRateTask>(m);
  controller_.add_task(momentum_task_, options_.com_weight / (mass * mass));
  angular_task_ = std::make_shared<AngularMomentumRateTask>(m);
  controller_.add_task(angular_task_, options_.angular_momentum_weight);
  pelvis_task_ = std::make_shared<AngularAccelerationTask>(m, pelvis_);
  controller_.add_task(pelvis_task_, options_.pelvis_weight);
  for (BodyId foot : feet) {
    foot_tasks_.push_back(std::make_shared<SpatialAccelerationTask>(m, foot));
    controller_.add_task(foot_tasks_.back(), options_.foot_weight);
  }
  feet_ = feet;
  for (JointId j = 0; j < m.num_joints(); ++j) {
    const Joint& joint = m.joint(j);
    if (joint.nv != 1 || joint.nq != 1 || on_foot_path[joint.child]) continue;
    auto task = std::make_shared<JointAccelerationTask>(m, j);
    controller_.add_task(task, options_.posture_weight);
    posture_tasks_.push_back(task);
    posture_joints_.push_back(j);
  }

  q_ref_ = nominal.q();
  com_target_ = center_of_mass(nominal) + options_.com_offset;
  pelvis_target_ = nominal.X_WB(pelvis_).R;
  // ω₀ of the pendulum from the CoM's height above the lowest foot contact.
  double ground = com_target_.z();
  for (int i = 0; i < controller_.num_contacts(); ++i) {
    const ContactSupport& c = controller_.contact(i);
    ground = std::min(ground, (nominal.X_WB(c.body).R * c.p_B + nominal.X_WB(c.body).p).z());
  }
  ground_height_ = ground;
  const double height = com_target_.z() - ground;
  if (!(height > 1e-3)) throw Error("StandingController: the nominal CoM is not above the feet");
  options_.com.omega0 = std::sqrt(m.gravity().norm() / height);
  if (options_.com_stiffness > 0) options_.com.k_dcm = options_.com_stiffness / options_.com.omega0;
  controller_.finalize();
}

void StandingController::add_contacts(const Mechanism& m, const std::vector<ContactPoint>& points,
                                      const std::vector<BodyId>& feet) {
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
  if (used_points == 0)
    throw Error("StandingController: none of the contact points of '" + m.name() + "' lies on the feet");
}

void StandingController::compute(double t, MechanismState<double>& state, VecX<double>& tau) {
  const double mass = controller_.context().mass;
  const Vec3<double> c = center_of_mass(state), cdot = center_of_mass_velocity(state);
  momentum_task_->set_desired(mass * dcm_com_acceleration(options_.com, c, cdot, com_reference(t)));
  // Centroidal angular momentum k = h_ang − c × h_lin (h about the world origin).
  const Momentum<double> h = momentum(state);
  angular_task_->set_desired(-options_.angular_momentum_damping * (h.ang - c.cross(h.lin)));
  pelvis_task_->set_desired(
      orientation_pd(options_.pelvis_orientation, state.X_WB(pelvis_).R, pelvis_target_, state.V_WB(pelvis_).ang));
  for (int i = 0; i < controller_.num_contacts(); ++i) {
    ContactSupport& support = controller_.contact(i);
    const Transform<double>& X = state.X_WB(support.body);
    support.active = (X.R * support.p_B + X.p).z() <= ground_height_ + options_.contact_activation_height;
  }
  if (options_.foot_damping > 0)
    for (std::size_t k = 0; k < feet_.size(); ++k) {
      // V_WB is the twist about the world origin, as the task's acceleration is.
      const Motion<double>& V = state.V_WB(feet_[k]);
      Motion<double> a;
      a.ang = -options_.foot_damping * V.ang;
      a.lin = -options_.foot_damping * V.lin;
      foot_tasks_[k]->set_desired(a);
    }
  const Mechanism& m = state.mechanism();
  for (std::size_t k = 0; k < posture_tasks_.size(); ++k) {
    const Joint& joint = m.joint(posture_joints_[k]);
    const double error = q_ref_[joint.q_index] - state.q()[joint.q_index];
    posture_tasks_[k]->set_desired(pd(options_.posture, error, -state.v()[joint.v_index]));
  }
  controller_.compute(t, state, tau);
}

}  // namespace robodyn::control
