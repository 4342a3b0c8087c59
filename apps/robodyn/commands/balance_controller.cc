// `robodyn balance-controller --lcm URL`: the controller process of a balancing run. Decodes
// every EST_ROBOT_STATE, runs the balancing controller on it and answers with a pure-torque
// ATLAS_COMMAND of the same utime. Exits on the simulator's stop message, on SIGINT/SIGTERM,
// or when the states stop (the simulator is gone); prints a one-line summary on stderr.
#include <cstdio>

#include "apps/robodyn/command_registry.h"
#include "robodyn/common/error.h"
#include "robodyn/scenarios/balance_controller_process.h"

namespace {

using namespace robodyn;

void run(const scenarios::BalanceControllerOptions& o) {
  // SIGINT/SIGTERM reach the node through main's process-wide request (common/interrupt.h); main
  // then exits 130/143 after this summary, as every command does (docs/cli.md).
  const nlohmann::json r = scenarios::run_balance_controller(o, nullptr);
  const auto& c = r["controller_compute_us"];
  std::fprintf(stderr,
               "balance-controller: %s; %ld states (%ld skipped, %ld missing, %ld rejected), %ld commands, %ld "
               "rejected stop messages, %ld non-finite torques; compute median %.1f µs, p99 %.1f µs, max %.1f µs\n",
               r["exit"].get<std::string>().c_str(), r["states_received"].get<long>(), r["states_skipped"].get<long>(),
               r["states_missing"].get<long>(), r["rejected_states"].get<long>(), r["commands_sent"].get<long>(),
               r["rejected_stops"].get<long>(), r["non_finite_torques"].get<long>(), c["median"].get<double>(),
               c["p99"].get<double>(), c["max"].get<double>());
  if (r["exit"] == "idle timeout")
    std::fprintf(stderr, "balance-controller: no state for %g s: the simulator is gone; exiting\n", o.idle_timeout);
}

void setup(CLI::App& app) {
  static scenarios::BalanceControllerOptions o;
  auto* cmd = app.add_subcommand("balance-controller", "Run the balancing controller on states received over LCM");
  cmd->add_option("--lcm", o.url, "LCM URL (required; udpm:// only inside a private network namespace)")->required();
  cmd->add_option("--controller", o.controller, std::string("Balancing controller: ") + scenarios::kBalanceControllers);
  cmd->add_option("--urdf", o.urdf, "Atlas URDF (default: models/atlas/atlas.urdf)")->check(CLI::ExistingFile);
  cmd->add_option("--rate", o.rate, "The simulator's tick rate [Hz], to count missing states")
      ->check(CLI::Range(1e-3, 1e4));
  cmd->add_option("--idle-timeout", o.idle_timeout, "Exit when no state has arrived for this long [s]")
      ->check(CLI::Range(1e-3, 3600.0));
  cmd->add_option("--startup-timeout", o.startup_timeout, "Wait this long for the first state [s]")
      ->check(CLI::Range(1e-3, 3600.0));
  cmd->add_option("--cpu", o.cpu, "Pin to this CPU (-1: no pinning)");
  cmd->add_option("--rt-priority", o.rt_priority, "Run at SCHED_FIFO real-time priority N (1-99; 0: normal)")
      ->check(CLI::Range(0, 99));
  cmd->add_option("--publish-delay-ms", o.publish_delay_ms,
                  "Tests: hold each command this long after its state arrived before sending it (a slow link)")
      ->check(CLI::Range(0.0, 999.0));
  cmd->add_option("--stats-file", o.stats_file, "Write the report (compute times, memory, counts) here as JSON");
  cmd->add_option("--compute-log", o.compute_log, "Write every compute time [µs] to this file, one a line");
  cmd->callback([] {
    if (o.url.empty())
      throw Error("--lcm: an explicit URL is required (e.g. udpm://239.255.76.67:7667?ttl=0 inside a private network namespace)");
    run(o);
  });
}

const robodyn::cli::RegisterCommand reg{"balance-controller", &setup};

}  // namespace
