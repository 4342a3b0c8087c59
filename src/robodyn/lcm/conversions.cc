#include "robodyn/lcm/conversions.h"

#include <cmath>

#include "robodyn/common/error.h"
#include "robodyn/common/printable.h"

namespace robodyn::lcm {

int64_t utime_from_seconds(double t) { return static_cast<int64_t>(std::floor(t * 1e6)); }

namespace {

Vec4<double> conjugate(const Vec4<double>& q) { return Vec4<double>(q[0], -q[1], -q[2], -q[3]); }

template <typename Vector>
void check_finite(const Vector& values, int n, const char* what) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(values[i]))
      throw Error(std::string("atlas_command_t: ") + what + "[" + std::to_string(i) + "] is not finite");
}

// The command law (apply_command) adds eight products of two fields, or of a field and the
// state; with every field within ±1e100 and the state too, each product stays below 1e200 and
// the torque is finite. A larger value is no gain any actuator has: the command is refused
// (counted as rejected, the previous one held) instead of letting one packet's overflow stop
// the plant.
constexpr double kLargestCommandValue = 1e100;

template <typename Vector>
void check_in_range(const Vector& values, int n, const char* what) {
  for (int i = 0; i < n; ++i)
    if (std::abs(values[i]) > kLargestCommandValue)
      throw Error(std::string("atlas_command_t: ") + what + "[" + std::to_string(i) + "] = " +
                  std::to_string(values[i]) + " is out of range (|value| <= 1e100)");
}

template <typename Names>
void check_names(const Names& got, const std::vector<std::string>& expected, const char* message_type,
                 const char* field) {
  for (size_t i = 0; i < expected.size(); ++i)
    if (got[i] != expected[i])
      throw Error(std::string(message_type) + ": " + field + "[" + std::to_string(i) + "] is '" + printable(got[i]) +
                  "'; expected '" + expected[i] + "' (joints in tree order)");
}

}  // namespace

BotCoreCodec::BotCoreCodec(const Mechanism& mechanism) : mechanism_(&mechanism) {
  for (JointId j = 0; j < mechanism.num_joints(); ++j) {
    const Joint& joint = mechanism.joint(j);
    if (joint.nv == 0) continue;
    if (&joint == mechanism.floating_base()) {
      floating_ = true;
      base_body_ = joint.child;
      X_PJ_ = joint.X_PJ;
      q_PJ_ = rotation_to_quaternion(joint.X_PJ.R);
      continue;
    }
    if (joint.nv != 1 || joint.nq != 1)
      throw Error("robot_state_t: joint '" + joint.name + "' (" + joint_type_name(joint.type) +
                  ") cannot be sent; expected a floating root and one-coordinate joints");
    names_.push_back(joint.name);
    q_index_.push_back(joint.q_index);
    v_index_.push_back(joint.v_index);
  }
  if (names_.size() > 32767) throw Error("robot_state_t: more than 32767 joints");
}

void BotCoreCodec::init_state_message(bot_core::robot_state_t& msg) const {
  const int n = num_joints();
  msg = bot_core::robot_state_t();
  msg.num_joints = static_cast<int16_t>(n);
  msg.joint_name = names_;
  msg.joint_position.assign(n, 0.0f);
  msg.joint_velocity.assign(n, 0.0f);
  msg.joint_effort.assign(n, 0.0f);
  msg.pose.rotation.w = 1.0;
}

void BotCoreCodec::init_command_message(bot_core::atlas_command_t& msg) const {
  const int n = num_joints();
  msg = bot_core::atlas_command_t();
  msg.num_joints = n;
  msg.joint_names = names_;
  for (auto* field : {&msg.position, &msg.velocity, &msg.effort, &msg.k_q_p, &msg.k_q_i, &msg.k_qd_p, &msg.k_f_p,
                      &msg.ff_qd, &msg.ff_qd_d, &msg.ff_f_d, &msg.ff_const})
    field->assign(n, 0.0);
  msg.ff_f_d.assign(n, 1.0);
  msg.k_effort.assign(n, 255);
  msg.desired_controller_period_ms = 1;
}

void BotCoreCodec::to_message(double t, MechanismState<double>& state, const VecX<double>& tau,
                              bot_core::robot_state_t& msg) const {
  msg.utime = utime_from_seconds(t);
  const VecX<double>& q = state.q();
  const VecX<double>& v = state.v();
  if (floating_) {
    const Joint& root = mechanism_->joint(0);
    const Vec4<double> qj(q[root.q_index], q[root.q_index + 1], q[root.q_index + 2], q[root.q_index + 3]);
    const Vec4<double> qw = quaternion_multiply(q_PJ_, qj);
    const Vec3<double> p = X_PJ_.transform_point(q.segment<3>(root.q_index + 4));
    const Mat3<double> R = X_PJ_.R * quaternion_to_rotation(qj);
    const Vec3<double> w = R * v.segment<3>(root.v_index);
    const Vec3<double> lin = R * v.segment<3>(root.v_index + 3);
    msg.pose.translation = {p.x(), p.y(), p.z()};
    msg.pose.rotation = {qw[0], qw[1], qw[2], qw[3]};
    msg.twist.linear_velocity = {lin.x(), lin.y(), lin.z()};
    msg.twist.angular_velocity = {w.x(), w.y(), w.z()};
  } else {
    const Transform<double>& X = state.X_WB(base_body_);
    const Vec4<double> qw = rotation_to_quaternion(X.R);
    msg.pose.translation = {X.p.x(), X.p.y(), X.p.z()};
    msg.pose.rotation = {qw[0], qw[1], qw[2], qw[3]};
    msg.twist.linear_velocity = {0, 0, 0};
    msg.twist.angular_velocity = {0, 0, 0};
  }
  for (int i = 0; i < num_joints(); ++i) {
    msg.joint_position[i] = static_cast<float>(q[q_index_[i]]);
    msg.joint_velocity[i] = static_cast<float>(v[v_index_[i]]);
    msg.joint_effort[i] = static_cast<float>(tau[v_index_[i]]);
  }
}

double BotCoreCodec::from_message(const bot_core::robot_state_t& msg, MechanismState<double>& state) const {
  const int n = num_joints();
  if (msg.num_joints != n || static_cast<int>(msg.joint_name.size()) != n ||
      static_cast<int>(msg.joint_position.size()) != n || static_cast<int>(msg.joint_velocity.size()) != n)
    throw Error("robot_state_t: " + std::to_string(msg.num_joints) + " joints; expected " + std::to_string(n) +
                " for " + mechanism_->name());
  check_names(msg.joint_name, names_, "robot_state_t", "joint_name");
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(msg.joint_position[i]) || !std::isfinite(msg.joint_velocity[i]))
      throw Error("robot_state_t: joint '" + names_[i] + "' position or velocity is not finite");
  const auto& tr = msg.pose.translation;
  const auto& rot = msg.pose.rotation;
  const auto& lv = msg.twist.linear_velocity;
  const auto& av = msg.twist.angular_velocity;
  const double base[] = {tr.x, tr.y, tr.z, rot.w, rot.x, rot.y, rot.z, lv.x, lv.y, lv.z, av.x, av.y, av.z};
  for (double x : base)
    if (!std::isfinite(x)) throw Error("robot_state_t: pose or twist is not finite");
  VecX<double>& q = state.mutable_q();
  VecX<double>& v = state.mutable_v();
  if (floating_) {
    Vec4<double> qw(rot.w, rot.x, rot.y, rot.z);
    const double norm = qw.norm();
    if (!(norm > 0.5 && norm < 1.5)) throw Error("robot_state_t: pose.rotation has norm " + std::to_string(norm) + "; expected a unit quaternion");
    qw /= norm;
    const Joint& root = mechanism_->joint(0);
    const Vec4<double> qj = quaternion_multiply(conjugate(q_PJ_), qw);
    const Mat3<double> R_WB = quaternion_to_rotation(qw);
    const Vec3<double> p = X_PJ_.R.transpose() * (Vec3<double>(tr.x, tr.y, tr.z) - X_PJ_.p);
    const Vec3<double> w = R_WB.transpose() * Vec3<double>(av.x, av.y, av.z);
    const Vec3<double> lin = R_WB.transpose() * Vec3<double>(lv.x, lv.y, lv.z);
    // Finite but huge entries (1e308) overflow in the rotation; the state must stay finite.
    if (!p.allFinite() || !w.allFinite() || !lin.allFinite())
      throw Error("robot_state_t: pose or twist is too large (overflows when rotated into the base frame)");
    q.segment<4>(root.q_index) = qj;
    q.segment<3>(root.q_index + 4) = p;
    v.segment<3>(root.v_index) = w;
    v.segment<3>(root.v_index + 3) = lin;
  }
  for (int i = 0; i < n; ++i) {
    q[q_index_[i]] = msg.joint_position[i];
    v[v_index_[i]] = msg.joint_velocity[i];
  }
  return static_cast<double>(msg.utime) * 1e-6;
}

void BotCoreCodec::torque_command(int64_t utime, const VecX<double>& tau, bot_core::atlas_command_t& msg) const {
  msg.utime = utime;
  for (int i = 0; i < num_joints(); ++i) msg.effort[i] = tau[v_index_[i]];
}

void BotCoreCodec::check_command(const bot_core::atlas_command_t& msg) const {
  const int n = num_joints();
  if (msg.num_joints != n || static_cast<int>(msg.joint_names.size()) != n)
    throw Error("atlas_command_t: " + std::to_string(msg.num_joints) + " joints; expected " + std::to_string(n) +
                " for " + mechanism_->name());
  check_names(msg.joint_names, names_, "atlas_command_t", "joint_names");
  const std::pair<const std::vector<double>*, const char*> fields[] = {
      {&msg.position, "position"}, {&msg.velocity, "velocity"}, {&msg.effort, "effort"},
      {&msg.k_q_p, "k_q_p"},       {&msg.k_q_i, "k_q_i"},       {&msg.k_qd_p, "k_qd_p"},
      {&msg.k_f_p, "k_f_p"},       {&msg.ff_qd, "ff_qd"},       {&msg.ff_qd_d, "ff_qd_d"},
      {&msg.ff_f_d, "ff_f_d"},     {&msg.ff_const, "ff_const"}};
  for (const auto& [field, name] : fields) {
    if (static_cast<int>(field->size()) != n) throw Error(std::string("atlas_command_t: ") + name + " has the wrong size");
    check_finite(*field, n, name);
    check_in_range(*field, n, name);
  }
  if (static_cast<int>(msg.k_effort.size()) != n) throw Error("atlas_command_t: k_effort has the wrong size");
}

void BotCoreCodec::apply_command(const bot_core::atlas_command_t& m, MechanismState<double>& state,
                                 const VecX<double>& f, double dt, VecX<double>& tau) const {
  tau.setZero();
  const VecX<double>& q = state.q();
  const VecX<double>& v = state.v();
  for (int i = 0; i < num_joints(); ++i) {
    const double qi = q[q_index_[i]], qdi = v[v_index_[i]], fi = f[v_index_[i]];
    const double e = m.position[i] - qi;
    const double law = m.ff_const[i] + m.k_q_p[i] * e + m.k_q_i[i] * e * dt + m.k_qd_p[i] * (m.velocity[i] - qdi) +
                       m.k_f_p[i] * (m.effort[i] - fi) + m.ff_qd[i] * qdi + m.ff_qd_d[i] * m.velocity[i] +
                       m.ff_f_d[i] * m.effort[i];
    tau[v_index_[i]] = (m.k_effort[i] / 255.0) * law;
  }
}

}  // namespace robodyn::lcm
