// A balancing run, the simulator side of `robodyn balance` and `robodyn sim-server`: the
// Atlas scene under a balancing controller at a fixed rate, the controller in this process
// (PeriodicController) or in another one over LCM, with an optional push on the pelvis and
// live viewer playback; returns the run's JSON summary.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "robodyn/scenarios/balance_controllers.h"

namespace robodyn::scenarios {

struct BalanceRunOptions {
  std::string urdf;  ///< empty: default_atlas_urdf()
  std::string controller = kDefaultBalanceController;
  double duration = 10.0;         ///< [s]
  double rate = 300.0;            ///< controller ticks [Hz]
  double dt = 0.0;                ///< RK4 step [s]; 0: half a controller period
  std::string lcm_url;            ///< empty: the controller runs in this process
  bool spawn_controller = false;  ///< with lcm_url: fork/exec `robodyn balance-controller`
  bool private_network = false;   ///< create LCM and the controller inside a private network
                                  ///< namespace (lcm::PrivateMulticastNetwork), then leave it
  /// With lcm_url: wait for each state's command (deterministic, as fast as possible) instead
  /// of the real-time plant that never waits (lcm/sim_link.h).
  bool lock_step = false;
  int actuation_delay = 1;     ///< real time: ticks from a state to its command's first use
  double timeout_ms = 50.0;    ///< lock step: wait per tick; real time: controller lost after this
  double push = 0.0;           ///< push on the pelvis [N] along push_direction
  Vec3<double> push_direction = Vec3<double>::UnitX();  ///< world, made unit (not zero)
  double push_time = 1.0;      ///< [s]
  double push_duration = 0.1;  ///< [s]
  /// A CoM sway target (amplitude 0: none): tracked by the QP controller, measured for any
  /// (com_tracking_error after the first second).
  double com_sway = 0.0;            ///< amplitude [m]
  double com_sway_frequency = 0.5;  ///< [Hz]
  char com_sway_axis = 'y';         ///< 'x' or 'y'
  bool view = false;
  int port = -1;
  double linger = 0.0;  ///< with view: keep serving afterwards [s] (−1: until Ctrl-C)
  /// Pacing: simulated seconds per wall second. < 0: the default — 1 in real time and with the
  /// viewer, else as fast as possible (0).
  double realtime = -1.0;
  bool quiet = false;     ///< no progress/viewer lines on stdout (JSON mode)
  int rt_priority = 0;    ///< > 0: SCHED_FIFO at this priority (this and the controller process)
  int cpu = -1;           ///< ≥ 0: pin this and the controller process to this CPU
  std::string cycle_log;  ///< non-empty: write every round trip (LCM) or compute time [µs] here
  std::string
      compute_log;  ///< non-empty: the controller process writes every compute time [µs] here
  double controller_publish_delay_ms = 0.0;  ///< tests: the spawned controller holds its commands
};

/// Runs the simulation side and returns the JSON summary (docs/lcm.md lists the keys:
/// timing, com_height, max_foot_slip, controller_compute_us, round_trip_us, deadline_misses,
/// late_commands, memory_kb, controller_lost_at, max_effort_ratio, status, …). Throws
/// robodyn::Error for set-up failures only. SIGINT/SIGTERM end the run early (status
/// stopped_by_callback). Status controller_lost: the controller stopped answering and had
/// not come back by the end (the local PD hold kept the robot up meanwhile).
nlohmann::json run_balance(const BalanceRunOptions& options);

}  // namespace robodyn::scenarios
