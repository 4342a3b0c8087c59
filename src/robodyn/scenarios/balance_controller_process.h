// The controller process of a balancing run over LCM (`robodyn balance-controller`): the
// scene's balancing controller behind an lcm::ControllerNode, answering every state with a
// pure-torque command, until the simulator's stop message, a signal or the simulator's
// silence. Returns a report; with stats_file also writes it there as JSON (how `robodyn
// balance --lcm` learns its child's compute times and memory).
#pragma once

#include <csignal>
#include <nlohmann/json.hpp>
#include <string>

#include "robodyn/scenarios/balance_controllers.h"

namespace robodyn::scenarios {

struct BalanceControllerOptions {
  std::string url;  ///< LCM URL (required)
  std::string controller = kDefaultBalanceController;
  std::string urdf;               ///< empty: default_atlas_urdf()
  double rate = 300.0;            ///< the simulator's tick rate [Hz] (to count missing states)
  double idle_timeout = 5.0;      ///< exit when no state has arrived for this long [s]
  double startup_timeout = 30.0;  ///< wait this long for the first state [s]
  int rt_priority = 0, cpu = -1;
  double publish_delay_ms = 0.0;  ///< tests: hold each command this long after its state
  std::string stats_file;         ///< non-empty: write the report here
  std::string compute_log;        ///< non-empty: every compute time [µs] here, one a line
};

/// {"exit", "states_received", "states_skipped", "states_missing", "rejected_states",
///  "rejected_stops", "commands_sent", "non_finite_torques", "controller_compute_us" {min,
///  median, p99, max, count}, "memory_kb" [after 1 s of states, at exit], "fallbacks" [...]}.
/// robodyn::Error when no state arrived within the start-up timeout.
nlohmann::json run_balance_controller(const BalanceControllerOptions& options,
                                      const volatile std::sig_atomic_t* stop_requested);

/// {min, median, p99, max, count} [µs] of a CycleStats summary.
nlohmann::json summary_json(double min, double median, double p99, double max, long count);

}  // namespace robodyn::scenarios
