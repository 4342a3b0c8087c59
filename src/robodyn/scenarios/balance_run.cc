// run_balance (balance_run.h): sets up the scene, the controller side (in this process, or
// LCM + the controller process), simulates, and summarizes.
#include "robodyn/scenarios/balance_run.h"

#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "robodyn/common/error.h"
#include "robodyn/dynamics/momentum.h"
#include "robodyn/lcm/lcm.h"
#include "robodyn/lcm/private_network.h"
#include "robodyn/scenarios/atlas_scene.h"
#include "robodyn/scenarios/lcm_remote_controller.h"
#include "robodyn/scenarios/live_playback.h"
#include "robodyn/scenarios/process.h"
#include "robodyn/sim/disturbance.h"
#include "robodyn/sim/sim.h"

namespace robodyn::scenarios {

namespace {

using Clock = std::chrono::steady_clock;
volatile std::sig_atomic_t g_interrupted = 0;

// The in-process controller's own compute time at each tick.
class TimedController : public Controller<double> {
 public:
  TimedController(Controller<double>& inner, long expected_ticks) : inner_(&inner) {
    times_.reserve(expected_ticks + 16);
  }
  void compute(double t, MechanismState<double>& state, VecX<double>& tau) override {
    const auto start = Clock::now();
    inner_->compute(t, state, tau);
    times_.add(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  bool failed() const override { return inner_->failed(); }
  const char* message() const override { return inner_->message(); }
  const lcm::CycleStats& times() const { return times_; }

 private:
  Controller<double>* inner_;
  lcm::CycleStats times_;
};

// What ticks the simulation: the controller in this process, or the LCM link to another one.
struct ControllerSide {
  std::unique_ptr<Controller<double>> local;
  std::unique_ptr<TimedController> timed;
  std::unique_ptr<lcm::LcmTransport> transport;
  std::unique_ptr<lcm::SimulatorLink> link;
  std::unique_ptr<LcmRemoteController> remote;
  std::unique_ptr<PeriodicController<double>> periodic;
  ChildProcess child;
};

void set_up_in_process(const BalanceRunOptions& o, AtlasScene& scene, long expected_ticks,
                       ControllerSide& side) {
  side.local = make_balance_controller(o.controller, scene.state, scene.contact);
  side.timed = std::make_unique<TimedController>(*side.local, expected_ticks);
  side.periodic =
      std::make_unique<PeriodicController<double>>(1.0 / o.rate, *side.timed, scene.mechanism.nv());
}

void set_up_lcm(const BalanceRunOptions& o, const std::string& urdf, AtlasScene& scene,
                long expected_ticks, ControllerSide& side) {
  if (o.spawn_controller)
    make_balance_controller(o.controller, scene.state, scene.contact);  // a bad name fails here
  if (o.lcm_url.rfind("memq://", 0) == 0)
    throw Error("--lcm " + o.lcm_url +
                ": memq:// stays inside one process, so the controller process cannot "
                "reach it; use udpm://239.255.76.67:7667?ttl=0 inside a private network namespace "
                "(docs/lcm.md), "
                "or leave out --lcm to run the controller in-process");
  // Everything with a socket (LCM, the controller process) is made inside the private
  // network, which the thread then leaves, so the viewer serves the host's 127.0.0.1.
  std::optional<lcm::PrivateMulticastNetwork> network;
  if (o.private_network) network.emplace();
  side.transport = std::make_unique<lcm::LcmTransport>(o.lcm_url);
  lcm::SimulatorLinkOptions lo;
  lo.period = 1.0 / o.rate;
  lo.timeout_ms = o.timeout_ms;
  lo.expected_ticks = expected_ticks;
  side.link = std::make_unique<lcm::SimulatorLink>(*side.transport, scene.mechanism, lo);
  side.remote = std::make_unique<LcmRemoteController>(*side.link);
  side.periodic =
      std::make_unique<RemotePeriodicController>(1.0 / o.rate, *side.remote, scene.mechanism.nv());
  if (o.spawn_controller)
    side.child.start({"balance-controller", "--lcm", o.lcm_url, "--controller", o.controller,
                      "--urdf", urdf, "--rt-priority", std::to_string(o.rt_priority), "--cpu",
                      std::to_string(o.cpu)});
  if (network) network->leave();
}

nlohmann::json cycle_json(const lcm::CycleSummary& s) {
  return {{"min", s.min_us},
          {"median", s.median_us},
          {"p99", s.p99_us},
          {"max", s.max_us},
          {"count", s.count}};
}

}  // namespace

nlohmann::json run_balance(const BalanceRunOptions& o) {
  if (!(o.rate > 0)) throw Error("--rate must be > 0 Hz");
  if (!(o.duration >= 0)) throw Error("--duration must be ≥ 0 s");
  const std::string urdf = o.urdf.empty() ? default_atlas_urdf() : o.urdf;
  set_realtime_priority(o.rt_priority);
  pin_to_cpu(o.cpu);
  AtlasScene scene(urdf);
  MechanismState<double>& state = scene.state;
  const double period = 1.0 / o.rate;
  const long expected_ticks = static_cast<long>(std::ceil(o.duration * o.rate)) + 1;

  ControllerSide side;
  if (o.lcm_url.empty())
    set_up_in_process(o, scene, expected_ticks, side);
  else
    set_up_lcm(o, urdf, scene, expected_ticks, side);
  lcm::SimulatorLink* link = side.link.get();
  PushOptions push;
  push.body = scene.mechanism.find_body("pelvis");
  push.force = Vec3<double>(o.push, 0, 0);
  push.start = o.push_time;
  push.duration = o.push_duration;
  PushDisturbance disturbed(side.periodic.get(), push);
  Controller<double>* controller = o.push != 0 ? &disturbed : side.periodic.get();

  SimulationOptions<double> so;
  so.integrator = IntegratorKind::rk4;
  so.integrator_options.dt = o.dt > 0 ? o.dt : period / 2;
  so.contact = &scene.contact;
  so.sample_interval = 0.01;
  so.record = false;
  so.realtime_rate = o.realtime > 0 ? o.realtime : (o.view ? 1.0 : 0.0);
  StandingMonitor monitor(state, &scene.contact);
  const double com_target = center_of_mass(state).z();

  std::ostream& info = o.quiet ? std::cerr : std::cout;
  std::optional<LivePlayback> playback;
  if (o.view) playback.emplace(scene.mechanism, state, o.port, info);
  g_interrupted = 0;
  auto old_int = std::signal(SIGINT, [](int) { g_interrupted = 1; });
  auto old_term = std::signal(SIGTERM, [](int) { g_interrupted = 1; });
  so.on_sample = [&](double t, MechanismState<double>& s) {
    monitor.update(s);
    if (playback) playback->on_sample(t, s);
    return !g_interrupted;
  };
  const auto result = simulate<double>(state, o.duration, controller, so);
  int controller_exit = 0;
  if (link) {
    link->send_stop();
    controller_exit = side.child.wait(5.0);
  }

  const double startup = side.remote ? side.remote->startup_seconds() : 0.0;
  const double wall = std::max(result.wall_time - startup, 1e-9);
  const Vec3<double> com = center_of_mass(state);
  lcm::CycleSummary cycle =
      link ? link->cycle_summary() : side.timed->times().summary(period * 1e6);
  const long late = link ? link->late_commands() : 0;
  const double com_error = std::max(std::abs(monitor.com_height_max() - com_target),
                                    std::abs(monitor.com_height_min() - com_target));
  const bool standing = result.ok() && monitor.com_height_min() > com_target - 0.1;
  nlohmann::json doc = {{"mode", link ? "lcm" : "in-process"},
                        {"lcm_url", o.lcm_url},
                        {"private_network", link && o.private_network},
                        {"controller", o.controller},
                        {"urdf", urdf},
                        {"rate", o.rate},
                        {"dt", so.integrator_options.dt},
                        {"duration", o.duration},
                        {"final_time", result.final_time},
                        {"controller_ticks", result.controller_ticks},
                        {"com_height",
                         {{"min", monitor.com_height_min()},
                          {"max", monitor.com_height_max()},
                          {"final", com.z()},
                          {"target", com_target},
                          {"max_error", com_error}}},
                        {"final_speed", state.v().norm()},
                        {"max_foot_slip", monitor.max_foot_slip()},
                        {"control_cycle_us", cycle_json(cycle)},
                        {"deadline_misses", cycle.deadline_misses + late},
                        {"late_commands", late},
                        {"commands_applied", link ? link->commands_applied()
                                                  : static_cast<long>(result.controller_ticks)},
                        {"rejected_commands", link ? link->rejected_commands() : 0},
                        {"stale_commands", link ? link->stale_commands() : 0},
                        {"push",
                         {{"force", o.push},
                          {"start", o.push_time},
                          {"duration", o.push_duration},
                          {"body", "pelvis"}}},
                        {"rt_priority", o.rt_priority},
                        {"cpu", o.cpu},
                        {"realtime", so.realtime_rate},
                        {"wall_time", result.wall_time},
                        {"startup_time", startup},
                        {"real_time_factor", result.final_time / wall},
                        {"standing", standing},
                        {"status", simulation_status_name(result.status)},
                        {"message", result.message}};
  if (o.spawn_controller) doc["controller_exit_code"] = controller_exit;
  if (!o.cycle_log.empty()) {
    std::ofstream log(o.cycle_log);
    for (double us : (link ? link->cycle_times() : side.timed->times()).samples())
      log << us << "\n";
    if (!log) throw Error("cannot write the control-cycle times to " + o.cycle_log);
    doc["cycle_log"] = o.cycle_log;
  }
  if (playback) playback->finish(state, o.linger, &g_interrupted);
  std::signal(SIGINT, old_int);
  std::signal(SIGTERM, old_term);
  return doc;
}

}  // namespace robodyn::scenarios
