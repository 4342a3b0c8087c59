// ControllerNode: the controller's side of the lock-step protocol. Each EST_ROBOT_STATE is
// decoded into a MechanismState, the control law fills τ, and a pure-torque ATLAS_COMMAND
// with the state's utime goes back. Bad states (wrong joints, NaN) and non-finite τ are
// counted and answered with nothing (the simulator's watchdog then holds its last command).
// run() returns on ROBODYN_STOP, when *stop_requested becomes non-zero (a signal handler),
// or when no state has arrived for the idle timeout (the simulator is gone).
#pragma once

#include <bot_core/atlas_command_t.hpp>
#include <bot_core/robot_state_t.hpp>
#include <csignal>
#include <functional>
#include <string>
#include <vector>

#include "robodyn/lcm/conversions.h"
#include "robodyn/lcm/cycle_stats.h"
#include "robodyn/lcm/transport.h"

namespace robodyn::lcm {

/// τ (nv, zeroed by the caller) for the state at time t — a Controller<double>::compute.
using ControlLaw = std::function<void(double t, MechanismState<double>& state, VecX<double>& tau)>;

struct ControllerNodeOptions {
  double startup_timeout_s = 30.0;  ///< wait this long for the first state
  double idle_timeout_s = 5.0;      ///< then exit if the states stop for this long
  long expected_states = 0;         ///< reserves the compute-time samples
};

enum class NodeExit { stop_message, stop_requested, idle_timeout, no_state };
const char* node_exit_name(NodeExit exit);

class ControllerNode {
 public:
  /// `state` (of the controller's mechanism) receives each decoded state; it must outlive the node.
  ControllerNode(LcmTransport& transport, MechanismState<double>& state, ControlLaw law,
                 const ControllerNodeOptions& options = {});

  NodeExit run(const volatile std::sig_atomic_t* stop_requested = nullptr);
  /// Handles one waiting state message if any (waiting up to timeout_ms); for tests.
  bool spin_once(int timeout_ms);

  long states_received() const { return received_; }
  long commands_sent() const { return sent_; }
  long rejected_states() const { return rejected_; }
  long bad_torques() const { return bad_torques_; }
  const std::string& last_error() const { return last_error_; }
  /// Decode + control law + encode per state [µs].
  const CycleStats& compute_times() const { return compute_; }

 private:
  void on_state(const void* data, int size);

  LcmTransport* transport_;
  MechanismState<double>* state_;
  ControlLaw law_;
  ControllerNodeOptions options_;
  BotCoreCodec codec_;
  bot_core::robot_state_t incoming_;
  bot_core::atlas_command_t command_;
  std::vector<uint8_t> buffer_;
  VecX<double> tau_;
  long received_ = 0, sent_ = 0, rejected_ = 0, bad_torques_ = 0;
  bool stop_ = false;
  std::string last_error_;
  CycleStats compute_;
};

}  // namespace robodyn::lcm
