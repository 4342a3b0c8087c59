// ControllerNode: the controller's side of the protocol. Each EST_ROBOT_STATE is decoded
// (lengths bounded before anything is allocated) into a MechanismState, the control law
// fills τ, and a pure-torque ATLAS_COMMAND carrying the state's utime goes back. When states
// arrive faster than the law runs, only the newest waiting one is answered; the others are
// counted as skipped, and gaps in the states' tick sequence as missing. Bad states (wrong
// joints, NaN, malformed) and non-finite τ are counted and answered with nothing (the
// simulator then holds its last command). ROBODYN_STOP must be a utime_t stamped with a
// utime at or up to one second after the last state received; other stop messages are
// rejected and counted. run() returns on a valid stop, when *stop_requested becomes non-zero
// (a signal handler), or when no state has arrived for the idle timeout (the simulator is
// gone).
#pragma once

#include <bot_core/atlas_command_t.hpp>
#include <bot_core/robot_state_t.hpp>
#include <chrono>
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
  double period = 1.0 / 300.0;      ///< the simulator's tick [s], to count missing states
  /// Tests only: hold every command this long after its state arrived before publishing it
  /// (a slow link), while the next states are still answered on time.
  double publish_delay_s = 0.0;
};

enum class NodeExit { stop_message, stop_requested, idle_timeout, no_state };
const char* node_exit_name(NodeExit exit);

class ControllerNode {
 public:
  /// `state` (of the controller's mechanism) receives each decoded state; it must outlive the node.
  ControllerNode(LcmTransport& transport, MechanismState<double>& state, ControlLaw law,
                 const ControllerNodeOptions& options = {});

  NodeExit run(const volatile std::sig_atomic_t* stop_requested = nullptr);
  /// Handles the waiting messages (waiting up to timeout_ms for the first), answers the newest
  /// state, publishes due delayed commands; returns whether a message arrived. For tests.
  bool spin_once(int timeout_ms);

  long states_received() const { return received_; }
  long states_skipped() const { return skipped_; }  ///< superseded by a newer one before answered
  long states_missing() const { return missing_; }  ///< ticks between consecutive states never seen
  long commands_sent() const { return sent_; }
  long rejected_states() const { return rejected_; }
  long rejected_stops() const { return rejected_stops_; }
  long bad_torques() const { return bad_torques_; }
  const std::string& last_error() const { return last_error_; }
  /// State received → command published [µs] (decode + control law + encode + publish).
  const CycleStats& compute_times() const { return compute_; }

 private:
  using Clock = std::chrono::steady_clock;
  struct Delayed {
    Clock::time_point due;
    std::vector<uint8_t> bytes;
    int size = 0;
  };
  void on_state(const void* data, int size);
  void on_stop(const void* data, int size);
  void answer_pending();
  void publish_due(Clock::time_point now);
  int wait_ms(int limit) const;

  LcmTransport* transport_;
  MechanismState<double>* state_;
  ControlLaw law_;
  ControllerNodeOptions options_;
  BotCoreCodec codec_;
  bot_core::robot_state_t incoming_;
  bot_core::atlas_command_t command_;
  std::vector<uint8_t> buffer_, pending_;
  int pending_size_ = 0;
  Clock::time_point pending_at_;
  std::vector<Delayed> delayed_;  // a ring, sized once
  int delayed_head_ = 0, delayed_count_ = 0;
  VecX<double> tau_;
  int64_t last_utime_ = -1;
  long received_ = 0, skipped_ = 0, missing_ = 0, sent_ = 0, rejected_ = 0, rejected_stops_ = 0,
       bad_torques_ = 0;
  bool stop_ = false, batching_ = false;
  std::string last_error_;
  CycleStats compute_;
};

}  // namespace robodyn::lcm
