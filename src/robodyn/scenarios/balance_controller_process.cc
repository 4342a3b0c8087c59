#include "robodyn/scenarios/balance_controller_process.h"

#include <algorithm>
#include <fstream>
#include <memory>

#include "robodyn/common/error.h"
#include "robodyn/lcm/controller_node.h"
#include "robodyn/scenarios/atlas_scene.h"
#include "robodyn/scenarios/process.h"

namespace robodyn::scenarios {

nlohmann::json summary_json(double min, double median, double p99, double max, long count) {
  return {{"min", min}, {"median", median}, {"p99", p99}, {"max", max}, {"count", count}};
}

nlohmann::json run_balance_controller(const BalanceControllerOptions& o,
                                      const volatile std::sig_atomic_t* stop_requested) {
  if (!(o.rate > 0 && o.rate <= 10000)) throw Error("--rate must be in (0, 10000] Hz");
  nlohmann::json fallbacks = nlohmann::json::array();
  if (std::string why = set_realtime_priority(o.rt_priority); !why.empty())
    fallbacks.push_back(why);
  if (std::string why = pin_to_cpu(o.cpu); !why.empty()) fallbacks.push_back(why);
  AtlasScene scene(o.urdf.empty() ? default_atlas_urdf() : o.urdf);
  std::unique_ptr<Controller<double>> controller =
      make_balance_controller(o.controller, scene.state, scene.contact);
  lcm::LcmTransport transport(o.url);
  MechanismState<double> state(scene.mechanism);
  state.resize_s(scene.contact.num_states());
  lcm::ControllerNodeOptions no;
  no.idle_timeout_s = o.idle_timeout;
  no.startup_timeout_s = o.startup_timeout;
  no.period = 1.0 / o.rate;
  no.expected_states = static_cast<long>(o.rate * 60 * 15);  // a 15-minute run without growing
  no.publish_delay_s = o.publish_delay_ms * 1e-3;
  // Resident memory after the first second of states (liblcm's buffers and the code's first
  // use are in by then), and at exit.
  long memory_start = -1, answered = 0;
  const long warm_up = std::max(1L, static_cast<long>(o.rate));
  lcm::ControllerNode node(
      transport, state,
      [&](double t, MechanismState<double>& s, VecX<double>& tau) {
        if (++answered == warm_up) memory_start = resident_memory_kb();
        controller->compute(t, s, tau);
      },
      no);
  const lcm::NodeExit exit = node.run(stop_requested);
  const lcm::CycleSummary c = node.compute_times().summary(0);
  nlohmann::json report = {
      {"exit", lcm::node_exit_name(exit)},
      {"states_received", node.states_received()},
      {"states_skipped", node.states_skipped()},
      {"states_missing", node.states_missing()},
      {"rejected_states", node.rejected_states()},
      {"rejected_stops", node.rejected_stops()},
      {"commands_sent", node.commands_sent()},
      {"non_finite_torques", node.bad_torques()},
      {"controller_compute_us", summary_json(c.min_us, c.median_us, c.p99_us, c.max_us, c.count)},
      {"memory_kb", {memory_start, resident_memory_kb()}},
      {"fallbacks", fallbacks}};
  if (!o.compute_log.empty()) {
    std::ofstream log(o.compute_log);
    for (double us : node.compute_times().samples()) log << us << "\n";
    if (!log) throw Error("cannot write the compute times to " + o.compute_log);
  }
  if (!o.stats_file.empty()) {
    std::ofstream out(o.stats_file);
    out << report.dump() << "\n";
    if (!out) throw Error("cannot write the controller's report to " + o.stats_file);
  }
  if (exit == lcm::NodeExit::no_state)
    throw Error("balance-controller: no state arrived at " + o.url + " within " +
                std::to_string(o.startup_timeout) + " s");
  return report;
}

}  // namespace robodyn::scenarios
