// SimulatorLink: the simulator's side of the lock-step protocol. At every controller tick the
// simulator publishes EST_ROBOT_STATE stamped with the tick's utime and waits for the
// ATLAS_COMMAND carrying the same utime, so the command computed from the state at t_k is
// applied over [t_k, t_k+1) exactly as an in-process zero-order-hold controller would be.
// The watchdog: a command that has not arrived within the timeout, or that fails the checks
// (wrong joints, NaN), is not applied — the last good command is held (its control law
// re-evaluated at the current state) and the event is counted and logged; commands for an
// earlier tick are dropped as stale. After too many missed ticks in a row the link gives up.
// Control-cycle time = publishing the state → receiving its command (steady clock, µs).
#pragma once

#include <bot_core/atlas_command_t.hpp>
#include <bot_core/robot_state_t.hpp>
#include <chrono>
#include <string>
#include <vector>

#include "robodyn/lcm/conversions.h"
#include "robodyn/lcm/cycle_stats.h"
#include "robodyn/lcm/transport.h"

namespace robodyn::lcm {

struct SimulatorLinkOptions {
  double period = 1.0 / 300.0;       ///< controller tick [s] (the deadline, and Δt of k_q_i)
  double timeout_ms = 50.0;          ///< wait per tick for the matching command
  double startup_timeout_s = 10.0;   ///< first tick: re-publish every 50 ms until answered
  int max_missed_in_a_row = 60;      ///< then tick() fails: the controller is gone (0.2 s at 300 Hz)
  long expected_ticks = 0;           ///< reserves the cycle-time samples
  int max_logged_events = 5;         ///< watchdog lines on stderr before going quiet
};

class SimulatorLink {
 public:
  SimulatorLink(LcmTransport& transport, const Mechanism& mechanism, const SimulatorLinkOptions& options);

  /// One tick at time t: publishes the state (with the τ applied so far as effort), waits for
  /// the command and writes τ (nv). Returns false once the link has given up (message()).
  bool tick(double t, MechanismState<double>& state, VecX<double>& tau);
  /// Tells the controller to exit (ROBODYN_STOP).
  void send_stop();

  const std::string& message() const { return message_; }
  long ticks() const { return ticks_; }
  long commands_applied() const { return applied_; }
  long late_commands() const { return late_; }        ///< ticks without a good command in time
  long rejected_commands() const { return rejected_; }  ///< failed the checks (also late)
  long stale_commands() const { return stale_; }      ///< arrived after their tick
  const CycleStats& cycle_times() const { return cycles_; }
  CycleSummary cycle_summary() const { return cycles_.summary(options_.period * 1e6); }
  const BotCoreCodec& codec() const { return codec_; }

 private:
  void on_command(const void* data, int size);
  bool wait_for_command(std::chrono::steady_clock::time_point until);
  void log_event(const char* what, double t);

  LcmTransport* transport_;
  BotCoreCodec codec_;
  SimulatorLinkOptions options_;
  bot_core::robot_state_t state_msg_;
  bot_core::atlas_command_t incoming_, held_;
  std::vector<uint8_t> buffer_;
  VecX<double> applied_tau_;
  int64_t expected_utime_ = 0;
  bool received_ = false, have_command_ = false;
  std::chrono::steady_clock::time_point received_at_;
  long ticks_ = 0, applied_ = 0, late_ = 0, rejected_ = 0, stale_ = 0;
  int missed_in_a_row_ = 0, logged_ = 0;
  std::string message_, reject_reason_;
  CycleStats cycles_;
};

}  // namespace robodyn::lcm
