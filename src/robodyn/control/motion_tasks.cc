#include "robodyn/control/motion_tasks.h"

#include "robodyn/common/error.h"
#include "robodyn/dynamics/jacobian.h"
#include "robodyn/dynamics/momentum.h"

namespace robodyn::control {
namespace {

void check_body(const Mechanism& m, BodyId body, const char* what) {
  if (body < 0 || body >= m.num_bodies())
    throw Error(std::string(what) + ": body index " + std::to_string(body) + " out of range [0, " +
                std::to_string(m.num_bodies()) + ")");
}

}  // namespace

ControlContext::ControlContext(const Mechanism& mechanism)
    : momentum_matrix(Mat6X<double>::Zero(6, mechanism.nv())), mass(mechanism.total_mass()) {}

void ControlContext::update(MechanismState<double>& state) {
  robodyn::momentum_matrix(state, momentum_matrix);
  momentum_rate_bias = robodyn::momentum_rate_bias(state);
  com = center_of_mass(state);
  com_velocity = center_of_mass_velocity(state);
}

MotionTask::MotionTask(int dimension, int nv) : J_(MatX<double>::Zero(dimension, nv)), b_(VecX<double>::Zero(dimension)) {}

SpatialAccelerationTask::SpatialAccelerationTask(const Mechanism& m, BodyId body, BodyId base, TaskFrame frame)
    : MotionTask(6, m.nv()), body_(body), base_(base), frame_(frame), J6_(Mat6X<double>::Zero(6, m.nv())) {
  check_body(m, body, "SpatialAccelerationTask");
  check_body(m, base, "SpatialAccelerationTask (base)");
  if (body == base) throw Error("SpatialAccelerationTask: body and base are the same body '" + m.body(body).name + "'");
}

void SpatialAccelerationTask::update(MechanismState<double>& state, const ControlContext&) {
  geometric_jacobian(state, body_, base_, J6_);
  Motion<double> bias = jacobian_dot_times_v(state, body_, base_);
  if (frame_ == TaskFrame::body) {
    const Transform<double> X_BW = state.X_WB(body_).inverse();
    transform_jacobian(J6_, X_BW);
    bias = transform(bias, X_BW);
  }
  J_ = J6_;
  b_.head<3>() = bias.ang - desired_.ang;
  b_.tail<3>() = bias.lin - desired_.lin;
}

AngularAccelerationTask::AngularAccelerationTask(const Mechanism& m, BodyId body, BodyId base)
    : MotionTask(3, m.nv()), body_(body), base_(base), J6_(Mat6X<double>::Zero(6, m.nv())) {
  check_body(m, body, "AngularAccelerationTask");
  check_body(m, base, "AngularAccelerationTask (base)");
  if (body == base) throw Error("AngularAccelerationTask: body and base are the same body '" + m.body(body).name + "'");
}

void AngularAccelerationTask::update(MechanismState<double>& state, const ControlContext&) {
  geometric_jacobian(state, body_, base_, J6_);
  J_ = J6_.topRows<3>();
  b_ = jacobian_dot_times_v(state, body_, base_).ang - desired_;
}

PointAccelerationTask::PointAccelerationTask(const Mechanism& m, BodyId body, const Vec3<double>& p_B)
    : MotionTask(3, m.nv()), body_(body), p_B_(p_B), Jp_(Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, m.nv())) {
  check_body(m, body, "PointAccelerationTask");
  if (body == 0) throw Error("PointAccelerationTask: a point of the world does not move");
}

void PointAccelerationTask::update(MechanismState<double>& state, const ControlContext&) {
  point_jacobian(state, body_, p_B_, Jp_);
  J_ = Jp_;
  b_ = point_jacobian_dot_times_v(state, body_, p_B_) - desired_;
}

LinearMomentumRateTask::LinearMomentumRateTask(const Mechanism& m) : MotionTask(3, m.nv()) {}

void LinearMomentumRateTask::update(MechanismState<double>&, const ControlContext& c) {
  J_ = c.momentum_matrix.bottomRows<3>();
  b_ = c.momentum_rate_bias.lin - desired_;
}

MomentumRateTask::MomentumRateTask(const Mechanism& m) : MotionTask(6, m.nv()) {}

void MomentumRateTask::update(MechanismState<double>&, const ControlContext& c) {
  // About the centre of mass: h_G,ang = h_ang − c × h_lin, and d/dt drops ċ × m ċ = 0.
  const auto A_ang = c.momentum_matrix.topRows<3>();
  const auto A_lin = c.momentum_matrix.bottomRows<3>();
  J_.topRows<3>() = A_ang - hat(c.com) * A_lin;
  J_.bottomRows<3>() = A_lin;
  const Force<double>& bias = c.momentum_rate_bias;
  b_.head<3>() = bias.ang - c.com.cross(bias.lin) - desired_.ang;
  b_.tail<3>() = bias.lin - desired_.lin;
}

AngularMomentumRateTask::AngularMomentumRateTask(const Mechanism& m) : MotionTask(3, m.nv()) {}

void AngularMomentumRateTask::update(MechanismState<double>&, const ControlContext& c) {
  // The angular rows of MomentumRateTask (about the centre of mass).
  // Written as two steps: a product inside a sum would be evaluated into a heap temporary.
  J_.noalias() = -hat(c.com) * c.momentum_matrix.bottomRows<3>();
  J_ += c.momentum_matrix.topRows<3>();
  b_ = c.momentum_rate_bias.ang - c.com.cross(c.momentum_rate_bias.lin) - desired_;
}

JointAccelerationTask::JointAccelerationTask(const Mechanism& m, JointId joint)
    : MotionTask(joint >= 0 && joint < m.num_joints() ? m.joint(joint).nv : 0, m.nv()), joint_(joint) {
  if (joint < 0 || joint >= m.num_joints())
    throw Error("JointAccelerationTask: joint index " + std::to_string(joint) + " out of range [0, " +
                std::to_string(m.num_joints()) + ")");
  if (m.joint(joint).nv == 0) throw Error("JointAccelerationTask: joint '" + m.joint(joint).name + "' is fixed");
  first_ = m.joint(joint).v_index;
  desired_ = VecX<double>::Zero(m.joint(joint).nv);
  for (int k = 0; k < dimension(); ++k) J_(k, first_ + k) = 1.0;
}

void JointAccelerationTask::update(MechanismState<double>&, const ControlContext&) { b_ = -desired_; }

}  // namespace robodyn::control
