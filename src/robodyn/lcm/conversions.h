// Conversions between a MechanismState and the bot_core messages (HumanoidLCMSim.jl's
// conventions for the bot_core types of openhumanoids/bot_core_lcmtypes; docs/lcm.md):
//  - robot_state_t: utime = floor(t·1e6); pose = the floating base's body frame in the world;
//    twist = its velocity in a world-aligned frame at the body origin (our floating joint's
//    v = [ω; v] is in the body frame, so both halves are rotated by R_WB); joints = every
//    one-degree-of-freedom joint in tree order, by name, as float32; effort = the τ applied.
//  - atlas_command_t: per joint τ = (k_effort/255)·[ff_const + k_q_p (q_d − q) + k_q_i (q_d − q) Δt
//    + k_qd_p (q̇_d − q̇) + k_f_p (f_d − f) + ff_qd q̇ + ff_qd_d q̇_d + ff_f_d f_d] — the full law, so
//    a controller may send gains; ours sends pure torque (ff_f_d = 1, k_effort = 255).
// Messages are sized once by init_*(); afterwards no conversion allocates (as long as the
// joint names keep their length, which they do). Bad messages throw robodyn::Error naming the
// field; nothing is written to the state or τ then.
#pragma once

#include <bot_core/atlas_command_t.hpp>
#include <bot_core/robot_state_t.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "robodyn/dynamics/mechanism_state.h"

namespace robodyn::lcm {

/// floor(t·1e6) [µs], as HumanoidLCMSim stamps its messages.
int64_t utime_from_seconds(double t);

class BotCoreCodec {
 public:
  /// The mechanism's root joint may be floating (then it is the message's pose) or fixed; every
  /// other moving joint must have one coordinate. robodyn::Error otherwise.
  explicit BotCoreCodec(const Mechanism& mechanism);

  const Mechanism& mechanism() const { return *mechanism_; }
  bool floating() const { return floating_; }
  int num_joints() const { return static_cast<int>(names_.size()); }
  const std::vector<std::string>& joint_names() const { return names_; }
  /// v index of message joint i (q index: q_index()[i]).
  const std::vector<int>& v_index() const { return v_index_; }
  const std::vector<int>& q_index() const { return q_index_; }

  /// Sizes the arrays and writes the names (and, for a command, the pure-torque gains).
  void init_state_message(bot_core::robot_state_t& msg) const;
  void init_command_message(bot_core::atlas_command_t& msg) const;

  /// State at time t with applied torque tau (nv) → msg (initialised by init_state_message).
  void to_message(double t, MechanismState<double>& state, const VecX<double>& tau,
                  bot_core::robot_state_t& msg) const;
  /// msg → state's q and v (s untouched); returns t = utime·1e-6. Checks the joint count and
  /// names, finiteness and the quaternion's norm (then normalises it).
  double from_message(const bot_core::robot_state_t& msg, MechanismState<double>& state) const;

  /// A pure-torque command for tau (nv) at utime → msg (initialised by init_command_message).
  void torque_command(int64_t utime, const VecX<double>& tau, bot_core::atlas_command_t& msg) const;
  /// Joint count and names, and every number finite.
  void check_command(const bot_core::atlas_command_t& msg) const;
  /// τ (nv; floating-base rows 0) from a checked command at `state`, with measured joint
  /// torques f (nv, e.g. the τ applied last) and the integral term's Δt [s].
  void apply_command(const bot_core::atlas_command_t& msg, MechanismState<double>& state,
                     const VecX<double>& measured_effort, double dt, VecX<double>& tau) const;

 private:
  const Mechanism* mechanism_;
  bool floating_ = false;
  BodyId base_body_ = 1;
  Transform<double> X_PJ_;       // root joint frame in the world
  Vec4<double> q_PJ_;            // its rotation as a quaternion
  std::vector<std::string> names_;
  std::vector<int> q_index_, v_index_;
};

}  // namespace robodyn::lcm
