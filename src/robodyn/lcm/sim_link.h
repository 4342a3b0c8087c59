// SimulatorLink: the simulator's side of the simulator/controller protocol, in one of two
// timings (docs/lcm.md):
//  - real time (the default): tick k is taken at the wall-clock deadline start + t_k/realtime
//    (absolute deadlines, clock_nanosleep TIMER_ABSTIME); the state is published and the plant
//    integrates on with the last command received, never waiting for the controller. The
//    command answering the state of tick j is applied from tick j + actuation_delay on (a
//    robot's servo loop: the command computed from what was measured one tick ago). A tick
//    whose due command has not arrived is a deadline miss (the older command is held); one
//    that then arrives before the following tick is a late command.
//  - lock step: the simulator publishes the state of tick k and waits (up to timeout_ms) for
//    the command carrying the same utime, so the two-process run is the same closed loop as
//    the in-process one. Deterministic, as fast as possible, and never real time.
// Every command must carry the utime of a state this link published: malformed ones,
// commands for states never sent, for states already answered (duplicates), for older states
// than one already accepted (out of order) or for states too old to be kept (stale) are
// rejected and counted, never applied. When no good command has arrived for timeout_ms (real
// time) or max_missed_in_a_row ticks (lock step) the controller is lost: the link switches
// to the fallback law (the simulator's local hold) until a controller answers again.
#pragma once

#include <array>
#include <bot_core/atlas_command_t.hpp>
#include <bot_core/robot_state_t.hpp>
#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "robodyn/lcm/conversions.h"
#include "robodyn/lcm/cycle_stats.h"
#include "robodyn/lcm/transport.h"

namespace robodyn::lcm {

/// τ (nv) for the state at time t when no controller answers (e.g. a PD hold).
using FallbackLaw = std::function<void(double t, MechanismState<double>& state, VecX<double>& tau)>;

struct SimulatorLinkOptions {
  double period = 1.0 / 300.0;  ///< controller tick [s] (also Δt of the command's k_q_i term)
  bool lock_step = false;       ///< true: wait for each state's command (see above)
  double realtime = 1.0;        ///< real time: wall seconds per simulated second = 1/realtime
  int actuation_delay = 1;   ///< real time: ticks from a state to its command's first use (1–4)
  double timeout_ms = 50.0;  ///< lock step: wait per tick; real time: lost after this long
  double startup_timeout_s = 10.0;  ///< first tick: re-publish every 50 ms until answered
  int max_missed_in_a_row = 60;     ///< lock step: lost after this many ticks without a command
  long expected_ticks = 0;          ///< reserves the statistics
  int max_logged_events = 5;        ///< watchdog lines on stderr before going quiet
  FallbackLaw fallback;             ///< the local hold; empty: hold the last command when lost
};

class SimulatorLink {
 public:
  SimulatorLink(LcmTransport& transport, const Mechanism& mechanism,
                const SimulatorLinkOptions& options);

  /// One tick at time t (t_k = k·period): publishes the state (with the τ applied so far as
  /// effort) and writes τ (nv) for [t_k, t_k+1). Returns false only when the controller never
  /// answered at start-up (message()).
  bool tick(double t, MechanismState<double>& state, VecX<double>& tau);
  /// Tells the controller to exit (ROBODYN_STOP, utime_t stamped with the last tick's utime).
  void send_stop();

  const std::string& message() const { return message_; }
  const SimulatorLinkOptions& options() const { return options_; }
  long ticks() const { return ticks_; }
  long commands_applied() const { return applied_; }  ///< distinct commands put to use
  long deadline_misses() const { return misses_; }    ///< ticks whose command was not there
  long late_commands() const { return late_; }        ///< arrived after their tick, before the next
  long rejected_commands() const {
    return rejected_;
  }                                               ///< malformed, failed checks, never-sent utime
  long stale_commands() const { return stale_; }  ///< for a state no longer kept / lock step: past
  long duplicate_commands() const { return duplicates_; }       ///< a second answer to one state
  long out_of_order_commands() const { return out_of_order_; }  ///< older than one already accepted
  long simulator_late_ticks() const {
    return sim_late_;
  }  ///< real time: ticks started > 1 period late
  long ticks_without_controller() const { return lost_ticks_; }  ///< under the fallback law
  bool controller_lost() const { return lost_; }
  double controller_lost_at() const { return lost_at_; }  ///< first loss [s], or −1
  double controller_regained_at() const {
    return regained_at_;
  }  ///< first answer after it [s], or −1
  int controller_losses() const { return losses_; }
  /// State published → its command received (steady clock) [µs].
  const CycleStats& round_trip_times() const { return round_trips_; }
  /// Per tick: how many ticks old the state is that the applied command answers.
  const CycleStats& command_ages() const { return ages_; }
  /// Wall time from the first state to its command (the controller's start-up) [s].
  double startup_seconds() const { return startup_s_; }
  const BotCoreCodec& codec() const { return codec_; }

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr int kKept = 64;  // published states remembered (utime, time sent, answered)
  static constexpr int kSlots = 8;  // accepted commands kept until their tick

  void on_command(const void* data, int size);
  bool accept(long j, Clock::time_point now);
  bool start_up(double t, int size);
  void wait_until(Clock::time_point deadline);
  void count_due(long k, Clock::time_point now);
  void choose_command(long k);
  void check_lost(double t, Clock::time_point now);
  void log_event(const char* what, double t);
  long published_index(int64_t utime) const;

  LcmTransport* transport_;
  BotCoreCodec codec_;
  SimulatorLinkOptions options_;
  bot_core::robot_state_t state_msg_;
  bot_core::atlas_command_t incoming_, held_;
  std::array<bot_core::atlas_command_t, kSlots> slots_;
  std::array<long, kSlots> slot_index_{};
  std::array<int64_t, kKept> sent_utime_{};
  std::array<Clock::time_point, kKept> sent_at_{};
  std::array<bool, kKept> answered_{}, overdue_{};
  std::vector<uint8_t> buffer_;
  VecX<double> applied_tau_;
  Clock::time_point wall_start_, last_good_;
  long ticks_ = 0, newest_sent_ = -1, newest_accepted_ = -1, in_use_ = -1;
  long applied_ = 0, misses_ = 0, late_ = 0, rejected_ = 0, stale_ = 0, duplicates_ = 0,
       out_of_order_ = 0;
  long sim_late_ = 0, lost_ticks_ = 0, missed_in_a_row_ = 0;
  bool lost_ = false, have_command_ = false;
  double lost_at_ = -1, regained_at_ = -1, startup_s_ = 0, now_t_ = 0;
  int losses_ = 0, logged_ = 0;
  std::string message_, reject_reason_;
  CycleStats round_trips_, ages_;
};

}  // namespace robodyn::lcm
