// `robodyn sim-server --lcm URL`: the simulator process of a balancing run. At every 300 Hz
// tick of the wall clock it publishes EST_ROBOT_STATE and integrates on with the last
// ATLAS_COMMAND received (or, with --lock-step, waits for each state's command), then prints
// the JSON summary. Start `robodyn balance-controller --lcm URL` next to it (`robodyn balance
// --lcm URL` does both); a controller started again after one died takes over.
#include <iostream>

#include "apps/robodyn/command_registry.h"
#include "apps/robodyn/exit_codes.h"
#include "robodyn/common/error.h"
#include "robodyn/scenarios/balance_run.h"

namespace {

using namespace robodyn;

void setup(CLI::App& app) {
  static scenarios::BalanceRunOptions o;
  static bool headless = true;
  auto* cmd = app.add_subcommand("sim-server", "Simulate Atlas in real time (or --lock-step), exchanging state and commands over LCM");
  cmd->add_option("--lcm", o.lcm_url, "LCM URL (required; udpm:// only inside a private network namespace)")->required();
  cmd->add_option("--duration", o.duration, "Simulated time [s]")->check(CLI::NonNegativeNumber);
  cmd->add_option("--rate", o.rate, "Controller rate [Hz]")->check(CLI::PositiveNumber);
  cmd->add_option("--timeout-ms", o.timeout_ms,
                  "The controller counts as lost (the local PD hold takes over) after this long without a good "
                  "command; with --lock-step also the wait per tick")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--lock-step", o.lock_step, "Wait for each state's command (deterministic, not real time)");
  cmd->add_option("--actuation-delay", o.actuation_delay, "Real time: ticks from a state to its command's first use (1-4)")
      ->check(CLI::Range(1, 4));
  cmd->add_option("--dt", o.dt, "RK4 step [s] (default: half a controller period)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--push", o.push, "Push the pelvis along +x with this force [N]")->check(CLI::Number);
  cmd->add_option("--push-time", o.push_time, "When the push starts [s]")->check(CLI::NonNegativeNumber);
  cmd->add_option("--urdf", o.urdf, "Atlas URDF (default: models/atlas/atlas.urdf)")->check(CLI::ExistingFile);
  cmd->add_option("--realtime", o.realtime, "Pace to this multiple of real time (default 1; with --lock-step 0: as fast as possible)")
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_flag("!--view", headless, "Serve the browser viewer while simulating");
  cmd->add_option("--cpu", o.cpu, "Pin to this CPU (with --lcm the controller process too; -1: no pinning)");
  cmd->add_option("--rt-priority", o.rt_priority, "Run at SCHED_FIFO real-time priority N (1-99; 0: normal), with --lcm the controller process too")
      ->check(CLI::Range(0, 99));
  cmd->add_option("--cycle-log", o.cycle_log, "Write every control-cycle time [µs] to this file, one a line");
  cmd->add_option("--port", o.port, "Viewer port");
  cmd->callback([] {
    if (o.lcm_url.empty())
      throw Error("--lcm: an explicit URL is required (e.g. udpm://239.255.76.67:7667?ttl=0 inside a private network namespace)");
    o.view = !headless;
    o.controller = "remote";
    o.quiet = true;
    const nlohmann::json doc = scenarios::run_balance(o);
    std::cout << doc.dump(2) << "\n";
    if (doc["status"] == "interrupted") throw cli::ExitWith(cli::interrupted_exit_code());
    if (doc["status"] != "completed")
      throw Error("sim-server: " + doc["status"].get<std::string>() + ": " + doc["message"].get<std::string>());
  });
}

const robodyn::cli::RegisterCommand reg{"sim-server", &setup};

}  // namespace
