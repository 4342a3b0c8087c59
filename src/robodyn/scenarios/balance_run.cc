// run_balance (balance_run.h): sets up the scene, the controller side (in this process, or
// LCM + the controller process), simulates, and summarizes.
#include "robodyn/scenarios/balance_run.h"

#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "robodyn/common/error.h"
#include "robodyn/control/standing_controller.h"
#include "robodyn/dynamics/momentum.h"
#include "robodyn/lcm/lcm.h"
#include "robodyn/lcm/private_network.h"
#include "robodyn/scenarios/atlas_scene.h"
#include "robodyn/scenarios/balance_controller_process.h"
#include "robodyn/scenarios/lcm_remote_controller.h"
#include "robodyn/scenarios/live_playback.h"
#include "robodyn/scenarios/process.h"
#include "robodyn/sim/disturbance.h"
#include "robodyn/sim/effort_limits.h"
#include "robodyn/sim/sim.h"

namespace robodyn::scenarios {

namespace {

using Clock = std::chrono::steady_clock;
using json = nlohmann::json;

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

// A fallen robot has nothing left to balance. The run calls it a fall when the CoM is 0.3 m
// below its target, or when the divergent component of motion ξ = c + ċ/ω₀ (dcm_com_law.h)
// is more than 0.5 m from the nominal CoM horizontally: without a step, a DCM that far out
// cannot be brought back (the feet reach ~0.15 m). From then on the run goes limp (τ = 0)
// instead of letting a balancing controller push against a world its plan no longer
// matches (feet on an edge, legs saturated), which made violent falls end as integrator
// divergences. The run then completes and reports standing: false and fell_at.
class FallGuard : public Controller<double> {
 public:
  FallGuard(Controller<double>& inner, const Vec3<double>& com0, double omega0)
      : inner_(&inner), com0_(com0), omega0_(omega0) {}
  void compute(double t, MechanismState<double>& state, VecX<double>& tau) override {
    if (!fallen_) {
      const Vec3<double> c = center_of_mass(state), xi = c + center_of_mass_velocity(state) / omega0_;
      if (c.z() < com0_.z() - 0.3 || (xi - com0_).head<2>().norm() > 0.5) fallen_at_ = t, fallen_ = true;
    }
    inner_->compute(t, state, tau);
    if (fallen_) tau.setZero();
  }
  double period() const override { return inner_->period(); }
  // Ticks still reach the inner side (an LCM link keeps its clock), only its τ is dropped.
  void tick(double t, MechanismState<double>& state) override { inner_->tick(t, state); }
  bool failed() const override { return inner_->failed(); }
  const char* message() const override { return inner_->message(); }
  double fallen_at() const { return fallen_ ? fallen_at_ : -1.0; }

 private:
  Controller<double>* inner_;
  Vec3<double> com0_;
  double omega0_, fallen_at_ = -1.0;
  bool fallen_ = false;
};

// What ticks the simulation: the controller in this process, or the LCM link to another one
// (with the local hold for when it is lost), behind the actuators' effort limits.
struct ControllerSide {
  std::unique_ptr<Controller<double>> local;
  std::unique_ptr<TimedController> timed;
  std::unique_ptr<PdHoldController> hold;
  std::unique_ptr<lcm::LcmTransport> transport;
  std::unique_ptr<lcm::SimulatorLink> link;
  std::unique_ptr<LcmRemoteController> remote;
  std::unique_ptr<PeriodicController<double>> periodic;
  std::unique_ptr<SaturatingController> saturating;
  ChildProcess child;
  std::string stats_file;  // the child's report
  ~ControllerSide() {
    if (!stats_file.empty()) std::remove(stats_file.c_str());
  }
};

std::string timing_name(const BalanceRunOptions& o) {
  if (o.lcm_url.empty()) return "in-process";
  return o.lock_step ? "lock-step" : "real-time";
}

// Simulated seconds per wall second (0: as fast as possible).
double pacing(const BalanceRunOptions& o) {
  if (o.realtime >= 0) return o.realtime;
  if (!o.lcm_url.empty() && !o.lock_step) return 1.0;
  return o.view ? 1.0 : 0.0;
}

void check_options(const BalanceRunOptions& o) {
  if (!(o.rate > 0 && o.rate <= 10000)) throw Error("--rate must be in (0, 10000] Hz");
  if (!(o.duration >= 0 && o.duration <= 86400)) throw Error("--duration must be in [0, 86400] s");
  if (!(o.timeout_ms > 0 && o.timeout_ms <= 60000))
    throw Error("--timeout-ms must be in (0, 60000] ms");
  const double pace = pacing(o);
  if (!(pace >= 0 && pace <= 100)) throw Error("--realtime must be in [0, 100]");
  if (timing_name(o) == "real-time" && pace == 0)
    throw Error(
        "--realtime 0 needs --lock-step: the real-time plant runs at a pace, it cannot run as fast "
        "as possible");
  if (o.actuation_delay < 1 || o.actuation_delay > 4)
    throw Error("--actuation-delay must be 1 to 4 ticks");
  if (!(o.controller_publish_delay_ms >= 0 && o.controller_publish_delay_ms < 1000))
    throw Error("--controller-delay-ms must be in [0, 1000) ms");
  const double n = o.push_direction.norm();
  if (!o.push_direction.allFinite() || !(n > 1e-9))
    throw Error("--push-direction must be a finite, non-zero vector X,Y,Z");
  if (!(o.com_sway >= 0 && o.com_sway <= 0.2)) throw Error("--com-sway must be in [0, 0.2] m");
  if (!(o.com_sway_frequency > 0 && o.com_sway_frequency <= 5))
    throw Error("--com-sway-frequency must be in (0, 5] Hz");
  if (o.com_sway_axis != 'x' && o.com_sway_axis != 'y') throw Error("--com-sway-axis must be x or y");
  if (o.com_sway > 0 && !o.lcm_url.empty())
    throw Error("--com-sway runs the controller in-process only; leave out --lcm");
}

control::ComSway sway_of(const BalanceRunOptions& o) {
  control::ComSway sway;
  sway.amplitude = o.com_sway;
  sway.frequency = o.com_sway_frequency;
  sway.axis = o.com_sway_axis == 'x' ? Vec3<double>::UnitX() : Vec3<double>::UnitY();
  return sway;
}

// The distance of the CoM from the run's CoM reference (the nominal CoM, swaying if asked),
// sampled after the first second so that the start-up transient does not count.
class ComTracking {
 public:
  ComTracking(const control::ComSway& sway, const Vec3<double>& c0) : sway_(sway), c0_(c0) {}
  void update(double t, MechanismState<double>& s) {
    if (t < 1.0) return;
    const double e = (center_of_mass(s) - control::com_sway_reference(sway_, c0_, t).position).norm();
    max_ = std::max(max_, e);
    sum_squares_ += e * e;
    ++count_;
  }
  json summary() const {
    if (count_ == 0) return nullptr;
    return {{"max", max_}, {"rms", std::sqrt(sum_squares_ / count_)}, {"samples", count_},
            {"amplitude", sway_.amplitude}, {"frequency", sway_.frequency}};
  }

 private:
  control::ComSway sway_;
  Vec3<double> c0_;
  double max_ = 0, sum_squares_ = 0;
  long count_ = 0;
};

void set_up_in_process(const BalanceRunOptions& o, AtlasScene& scene, long expected_ticks,
                       ControllerSide& side) {
  side.local = make_balance_controller(o.controller, scene.state, scene.contact, {.sway = sway_of(o)});
  side.timed = std::make_unique<TimedController>(*side.local, expected_ticks);
  side.periodic =
      std::make_unique<PeriodicController<double>>(1.0 / o.rate, *side.timed, scene.mechanism.nv());
}

std::string temporary_file(const char* prefix) {
  std::string path = std::string("/tmp/") + prefix + "-XXXXXX";
  const int fd = mkstemp(path.data());
  if (fd < 0) throw Error("cannot create a temporary file for the controller's report in /tmp");
  close(fd);
  return path;
}

std::vector<std::string> controller_arguments(const BalanceRunOptions& o, const std::string& urdf,
                                              const std::string& stats_file) {
  std::vector<std::string> args = {"balance-controller",
                                   "--lcm",
                                   o.lcm_url,
                                   "--controller",
                                   o.controller,
                                   "--urdf",
                                   urdf,
                                   "--rate",
                                   std::to_string(o.rate),
                                   "--rt-priority",
                                   std::to_string(o.rt_priority),
                                   "--cpu",
                                   std::to_string(o.cpu),
                                   "--stats-file",
                                   stats_file};
  if (!o.compute_log.empty()) {
    args.push_back("--compute-log");
    args.push_back(o.compute_log);
  }
  if (o.controller_publish_delay_ms > 0) {
    args.push_back("--publish-delay-ms");
    args.push_back(std::to_string(o.controller_publish_delay_ms));
  }
  return args;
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
  side.hold = std::make_unique<PdHoldController>(make_pd_hold(scene.state, &scene.contact));
  // Everything with a socket (LCM, the controller process) is made inside the private
  // network, which the thread then leaves, so the viewer serves the host's 127.0.0.1.
  std::optional<lcm::PrivateMulticastNetwork> network;
  if (o.private_network) network.emplace();
  side.transport = std::make_unique<lcm::LcmTransport>(o.lcm_url);
  lcm::SimulatorLinkOptions lo;
  lo.period = 1.0 / o.rate;
  lo.lock_step = o.lock_step;
  lo.realtime = o.lock_step ? 1.0 : pacing(o);
  lo.actuation_delay = o.actuation_delay;
  lo.timeout_ms = o.timeout_ms;
  lo.expected_ticks = expected_ticks;
  PdHoldController* hold = side.hold.get();
  lo.fallback = [hold](double t, MechanismState<double>& s, VecX<double>& tau) {
    hold->compute(t, s, tau);
  };
  side.link = std::make_unique<lcm::SimulatorLink>(*side.transport, scene.mechanism, lo);
  side.remote = std::make_unique<LcmRemoteController>(*side.link);
  side.periodic =
      std::make_unique<RemotePeriodicController>(1.0 / o.rate, *side.remote, scene.mechanism.nv());
  if (o.spawn_controller) {
    side.stats_file = temporary_file("robodyn-controller");
    side.child.start(controller_arguments(o, urdf, side.stats_file));
  }
  if (network) network->leave();
}

json stats_json(const lcm::CycleStats& stats) {
  const lcm::CycleSummary s = stats.summary(0);
  if (s.count == 0) return nullptr;
  return summary_json(s.min_us, s.median_us, s.p99_us, s.max_us, s.count);
}

// The LCM figures: the link's counts and times, and the controller process's own report.
void add_lcm_summary(json& doc, const BalanceRunOptions& o, ControllerSide& side,
                     int controller_exit) {
  const lcm::SimulatorLink& link = *side.link;
  json child = nullptr;
  if (!side.stats_file.empty()) {
    std::ifstream in(side.stats_file);
    child = json::parse(in, nullptr, false);
    if (child.is_discarded()) child = nullptr;
  }
  doc["controller_compute_us"] = child.is_object() ? child["controller_compute_us"] : json(nullptr);
  doc["round_trip_us"] = stats_json(link.round_trip_times());
  doc["command_age_ticks"] = stats_json(link.command_ages());
  doc["memory_kb"]["controller"] = child.is_object() ? child["memory_kb"] : json(nullptr);
  doc["controller_report"] = child;
  doc["deadline_misses"] = o.lock_step ? json(nullptr) : json(link.deadline_misses());
  doc["late_commands"] = o.lock_step ? json(nullptr) : json(link.late_commands());
  if (o.lock_step) doc["command_timeouts"] = link.deadline_misses();
  doc["actuation_delay_ticks"] = o.lock_step ? 0 : o.actuation_delay;
  doc["simulator_late_ticks"] = link.simulator_late_ticks();
  doc["commands_applied"] = link.commands_applied();
  doc["rejected_commands"] = link.rejected_commands();
  doc["stale_commands"] = link.stale_commands();
  doc["duplicate_commands"] = link.duplicate_commands();
  doc["out_of_order_commands"] = link.out_of_order_commands();
  doc["controller_lost_at"] =
      link.controller_lost_at() >= 0 ? json(link.controller_lost_at()) : json(nullptr);
  doc["controller_regained_at"] =
      link.controller_regained_at() >= 0 ? json(link.controller_regained_at()) : json(nullptr);
  doc["controller_losses"] = link.controller_losses();
  doc["ticks_without_controller"] = link.ticks_without_controller();
  doc["startup_time"] = link.startup_seconds();
  if (o.spawn_controller) doc["controller_exit_code"] = controller_exit;
}

void write_cycle_log(const std::string& path, const lcm::CycleStats& stats) {
  std::ofstream log(path);
  for (double us : stats.samples()) log << us << "\n";
  if (!log) throw Error("cannot write the cycle times to " + path);
}

}  // namespace

json run_balance(const BalanceRunOptions& o) {
  check_options(o);
  const std::string urdf = o.urdf.empty() ? default_atlas_urdf() : o.urdf;
  json fallbacks = json::array();
  if (std::string why = set_realtime_priority(o.rt_priority); !why.empty())
    fallbacks.push_back(why);
  if (std::string why = pin_to_cpu(o.cpu); !why.empty()) fallbacks.push_back(why);
  AtlasScene scene(urdf);
  MechanismState<double>& state = scene.state;
  const double period = 1.0 / o.rate;
  const long expected_ticks = static_cast<long>(std::ceil(o.duration * o.rate)) + 1;

  ControllerSide side;
  if (o.lcm_url.empty())
    set_up_in_process(o, scene, expected_ticks, side);
  else
    set_up_lcm(o, urdf, scene, expected_ticks, side);
  side.saturating = std::make_unique<SaturatingController>(*side.periodic, scene.mechanism);
  PushOptions push;
  push.body = scene.mechanism.find_body("pelvis");
  const Vec3<double> direction = o.push_direction.normalized();
  push.force = o.push * direction;
  push.start = o.push_time;
  push.duration = o.push_duration;
  const Vec3<double> com0 = center_of_mass(state);
  // ω₀ = √(g / h), h the CoM height above the lowest contact point.
  const double feet_z = contact_point_positions(state, scene.contact).row(2).minCoeff();
  FallGuard guard(*side.saturating, com0, std::sqrt(scene.mechanism.gravity().norm() / (com0.z() - feet_z)));
  PushDisturbance disturbed(&guard, push);
  Controller<double>* controller = o.push != 0 ? static_cast<Controller<double>*>(&disturbed) : &guard;

  SimulationOptions<double> so;
  so.integrator = IntegratorKind::rk4;
  so.integrator_options.dt = o.dt > 0 ? o.dt : period / 2;
  so.contact = &scene.contact;
  so.sample_interval = 0.01;
  so.record = false;
  // The real-time link keeps the wall clock itself (absolute deadlines per tick).
  so.realtime_rate = timing_name(o) == "real-time" ? 0.0 : pacing(o);
  StandingMonitor monitor(state, &scene.contact);
  const double com_target = center_of_mass(state).z();
  ComTracking tracking(sway_of(o), center_of_mass(state));

  std::ostream& info = o.quiet ? std::cerr : std::cout;
  std::optional<LivePlayback> playback;
  if (o.view) playback.emplace(scene.mechanism, state, o.port, info);
  // Resident memory after a second of running (liblcm's buffers and the code's first use are
  // in by then), and at the end: flat memory means these two agree.
  long memory_start = -1;
  so.on_sample = [&](double t, MechanismState<double>& s) {
    if (memory_start < 0 && t >= std::min(1.0, 0.5 * o.duration)) memory_start = resident_memory_kb();
    monitor.update(s);
    tracking.update(t, s);
    if (playback) playback->on_sample(t, s);
    // SIGINT/SIGTERM: simulate() itself checks the process-wide request at every step
    // (common/interrupt.h), ends with status "interrupted", and the command exits 130/143.
    return true;
  };
  const auto result = simulate<double>(state, o.duration, controller, so);
  const long memory_end = resident_memory_kb();
  int controller_exit = 0;
  if (side.link) {
    side.link->send_stop();
    controller_exit = side.child.wait(5.0);
  }

  const double startup = side.link ? side.link->startup_seconds() : 0.0;
  const double wall = std::max(result.wall_time - startup, 1e-9);
  const Vec3<double> com = center_of_mass(state);
  const double com_error = std::max(std::abs(monitor.com_height_max() - com_target),
                                    std::abs(monitor.com_height_min() - com_target));
  const bool standing = result.ok() && monitor.com_height_min() > com_target - 0.1;
  const bool lost = side.link && side.link->controller_lost();
  json doc = {
      {"mode", side.link ? "lcm" : "in-process"},
      {"timing", timing_name(o)},
      {"lock_step", o.lock_step && side.link},
      {"lcm_url", o.lcm_url},
      {"private_network", side.link && o.private_network},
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
      {"max_effort_ratio", side.saturating->max_effort_ratio()},
      {"max_requested_effort_ratio", side.saturating->max_requested_effort_ratio()},
      {"saturated_ticks", side.saturating->saturated_ticks()},
      {"push",
       {{"force", o.push},
        {"start", o.push_time},
        {"duration", o.push_duration},
        {"direction", {direction.x(), direction.y(), direction.z()}},
        {"body", "pelvis"}}},
      {"com_tracking_error", tracking.summary()},
      {"fell_at", guard.fallen_at() >= 0 ? json(guard.fallen_at()) : json(nullptr)},
      {"rt_priority", o.rt_priority},
      {"cpu", o.cpu},
      {"fallbacks", fallbacks},
      {"realtime", pacing(o)},
      {"wall_time", result.wall_time},
      {"real_time_factor", result.final_time / wall},
      {"memory_kb", {{"simulator", {memory_start, memory_end}}}},
      {"standing", standing},
      {"status", lost && result.ok() ? "controller_lost" : simulation_status_name(result.status)},
      {"message", lost && result.ok()
                      ? "the controller stopped answering at t = " +
                            std::to_string(side.link->controller_lost_at()) +
                            " s and did not come back; the local PD hold kept the robot up"
                      : result.message}};
  if (side.link) {
    add_lcm_summary(doc, o, side, controller_exit);
  } else {
    doc["controller_compute_us"] = stats_json(side.timed->times());
    doc["commands_applied"] = result.controller_ticks;
    if (auto* qp = dynamic_cast<control::StandingController*>(side.local.get()))
      doc["controller_fallbacks"] = qp->momentum_controller().fallbacks();
  }
  if (!o.cycle_log.empty()) {
    write_cycle_log(o.cycle_log, side.link ? side.link->round_trip_times() : side.timed->times());
    doc["cycle_log"] = o.cycle_log;
  }
  if (playback) playback->finish(state, o.linger);
  return doc;
}

}  // namespace robodyn::scenarios
