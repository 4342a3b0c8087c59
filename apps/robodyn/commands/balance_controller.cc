// `robodyn balance-controller --lcm URL`: the controller process of a balancing run. Decodes
// every EST_ROBOT_STATE, runs the balancing controller on it and answers with a pure-torque
// ATLAS_COMMAND of the same utime. Exits on the simulator's stop message, on SIGINT/SIGTERM,
// or when the states stop; prints a one-line summary on stderr.
#include <cstdio>
#include <csignal>

#include "apps/robodyn/command_registry.h"
#include "robodyn/common/error.h"
#include "robodyn/lcm/lcm.h"
#include "robodyn/scenarios/atlas_scene.h"
#include "robodyn/scenarios/balance_controllers.h"
#include "robodyn/scenarios/process.h"

namespace {

using namespace robodyn;

volatile std::sig_atomic_t g_stop = 0;

struct Options {
  std::string url, controller = scenarios::kDefaultBalanceController, urdf;
  double idle_timeout = 5.0, startup_timeout = 30.0;
  int rt_priority = 0, cpu = -1;
};

void run(const Options& o) {
  scenarios::set_realtime_priority(o.rt_priority);
  scenarios::pin_to_cpu(o.cpu);
  scenarios::AtlasScene scene(o.urdf.empty() ? scenarios::default_atlas_urdf() : o.urdf);
  std::unique_ptr<Controller<double>> controller = scenarios::make_balance_controller(o.controller, scene.state, scene.contact);
  lcm::LcmTransport transport(o.url);
  MechanismState<double> state(scene.mechanism);
  state.resize_s(scene.contact.num_states());
  lcm::ControllerNodeOptions no;
  no.idle_timeout_s = o.idle_timeout;
  no.startup_timeout_s = o.startup_timeout;
  no.expected_states = 300 * 60;
  lcm::ControllerNode node(
      transport, state,
      [&](double t, MechanismState<double>& s, VecX<double>& tau) { controller->compute(t, s, tau); }, no);
  std::signal(SIGINT, [](int) { g_stop = 1; });
  std::signal(SIGTERM, [](int) { g_stop = 1; });
  const lcm::NodeExit exit = node.run(&g_stop);
  const lcm::CycleSummary c = node.compute_times().summary(0);
  std::fprintf(stderr,
               "balance-controller: %s; %ld states, %ld commands, %ld rejected states, %ld non-finite torques; "
               "compute median %.1f µs, p99 %.1f µs, max %.1f µs\n",
               lcm::node_exit_name(exit), node.states_received(), node.commands_sent(), node.rejected_states(),
               node.bad_torques(), c.median_us, c.p99_us, c.max_us);
  if (exit == lcm::NodeExit::no_state)
    throw Error("balance-controller: no state arrived at " + o.url + " within " + std::to_string(o.startup_timeout) + " s");
}

void setup(CLI::App& app) {
  static Options o;
  auto* cmd = app.add_subcommand("balance-controller", "Run the balancing controller on states received over LCM");
  cmd->add_option("--lcm", o.url, "LCM URL (required; udpm:// only inside a private network namespace)")->required();
  cmd->add_option("--controller", o.controller, std::string("Balancing controller: ") + scenarios::kBalanceControllers);
  cmd->add_option("--urdf", o.urdf, "Atlas URDF (default: models/atlas/atlas.urdf)")->check(CLI::ExistingFile);
  cmd->add_option("--idle-timeout", o.idle_timeout, "Exit when no state has arrived for this long [s]")->check(CLI::PositiveNumber);
  cmd->add_option("--startup-timeout", o.startup_timeout, "Wait this long for the first state [s]")->check(CLI::PositiveNumber);
  cmd->add_option("--cpu", o.cpu, "Pin to this CPU (with --lcm the controller process too; -1: no pinning)");
  cmd->add_option("--rt-priority", o.rt_priority, "Run at SCHED_FIFO real-time priority N (1-99; 0: normal)")
      ->check(CLI::Range(0, 99));
  cmd->callback([] { run(o); });
}

const robodyn::cli::RegisterCommand reg{"balance-controller", &setup};

}  // namespace
