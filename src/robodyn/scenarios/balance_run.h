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
  double timeout_ms = 50.0;       ///< watchdog: wait per tick for the command
  double push = 0.0;              ///< horizontal push on the pelvis [N] (along +x)
  double push_time = 1.0;         ///< [s]
  double push_duration = 0.1;     ///< [s]
  bool view = false;
  int port = -1;
  double linger = 0.0;    ///< with view: keep serving afterwards [s] (−1: until Ctrl-C)
  double realtime = 0.0;  ///< pace to this multiple of real time (0: as fast as possible)
  bool quiet = false;     ///< no progress/viewer lines on stdout (JSON mode)
  int rt_priority = 0;    ///< > 0: SCHED_FIFO at this priority (this and the controller process)
  int cpu = -1;           ///< ≥ 0: pin this and the controller process to this CPU
  std::string cycle_log;  ///< non-empty: write every control-cycle time [µs] here, one a line
};

/// Runs the simulation side and returns the JSON summary (com_height_*, final_speed,
/// max_foot_slip, control_cycle_us, deadline_misses, late_commands, real_time_factor,
/// status, …). Throws robodyn::Error for set-up failures only. SIGINT/SIGTERM end the run
/// early (status stopped_by_callback).
nlohmann::json run_balance(const BalanceRunOptions& options);

}  // namespace robodyn::scenarios
