// `robodyn sim-server --lcm URL`: the simulator process of a balancing run. At every 300 Hz
// tick it publishes EST_ROBOT_STATE and waits for the matching ATLAS_COMMAND (lock step;
// the watchdog holds the last command when one is late), then prints the summary. Start
// `robodyn balance-controller --lcm URL` next to it (`robodyn balance --lcm URL` does both).
#include <iostream>

#include "apps/robodyn/command_registry.h"
#include "robodyn/common/error.h"
#include "robodyn/scenarios/balance_run.h"

namespace {

using namespace robodyn;

void setup(CLI::App& app) {
  static scenarios::BalanceRunOptions o;
  static bool headless = true;
  auto* cmd = app.add_subcommand("sim-server", "Simulate Atlas and exchange state and commands over LCM in lock step");
  cmd->add_option("--lcm", o.lcm_url, "LCM URL (required; udpm:// only inside a private network namespace)")->required();
  cmd->add_option("--duration", o.duration, "Simulated time [s]")->check(CLI::NonNegativeNumber);
  cmd->add_option("--rate", o.rate, "Controller rate [Hz]")->check(CLI::PositiveNumber);
  cmd->add_option("--timeout-ms", o.timeout_ms, "Wait this long per tick for the command, then hold the last one")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--dt", o.dt, "RK4 step [s] (default: half a controller period)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--push", o.push, "Push the pelvis along +x with this force [N]")->check(CLI::Number);
  cmd->add_option("--push-time", o.push_time, "When the push starts [s]")->check(CLI::NonNegativeNumber);
  cmd->add_option("--urdf", o.urdf, "Atlas URDF (default: models/atlas/atlas.urdf)")->check(CLI::ExistingFile);
  cmd->add_option("--realtime", o.realtime, "Pace to this multiple of real time (0: as fast as possible)")
      ->check(CLI::NonNegativeNumber);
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
    if (doc["status"] != "completed") throw Error("sim-server: " + doc["message"].get<std::string>());
  });
}

const robodyn::cli::RegisterCommand reg{"sim-server", &setup};

}  // namespace
