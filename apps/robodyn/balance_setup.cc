#include "apps/robodyn/balance_setup.h"

#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <thread>

#include "robodyn/common/error.h"
#include "robodyn/control/standing_controller.h"
#include "robodyn/dynamics/momentum.h"
#include "robodyn/lcm/lcm.h"
#include "robodyn/lcm/private_network.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/disturbance.h"
#include "robodyn/sim/sim.h"
#include "robodyn/viz/mechanism_visualizer.h"

namespace robodyn::cli {

// ---- The controller choice: add a controller here and to kBalanceControllers. ----
std::unique_ptr<Controller<double>> make_balance_controller(const std::string& name,
                                                            MechanismState<double>& nominal_state,
                                                            const SoftContact& contact) {
  if (name == "pd-hold") return std::make_unique<PdHoldController>(make_pd_hold(nominal_state, &contact));
  if (name == "qp") return std::make_unique<control::StandingController>(nominal_state.mechanism(), contact.points(), nominal_state);
  throw Error("--controller '" + name + "'; expected one of: " + kBalanceControllers);
}

AtlasScene::AtlasScene(const std::string& urdf)
    : mechanism(mechanism_from_urdf(urdf, {.floating = true})),
      contact(mechanism, contact_points_from_collisions(mechanism), {HalfSpace::ground()}, atlas_contact_model()),
      state(mechanism) {
  if (contact.points().empty())
    throw Error(urdf + ": balancing needs contact points, but the model has no zero-radius collision spheres");
  if (set_atlas_nominal_configuration(state) == 0) state.set_zero();
  state.resize_s(contact.num_states());
  place_on_ground(state, contact);
}

std::string default_atlas_urdf() {
  namespace fs = std::filesystem;
  const fs::path relative = "models/atlas/atlas.urdf";
  std::vector<fs::path> tried = {fs::current_path() / relative};
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    tried.push_back(exe.parent_path() / "../.." / relative);            // build/bin/robodyn in a checkout
    tried.push_back(exe.parent_path() / "../share/robodyn" / relative);  // an install tree
  }
  std::string list;
  for (const fs::path& p : tried) {
    if (fs::exists(p)) return fs::weakly_canonical(p).string();
    list += (list.empty() ? "" : ", ") + p.string();
  }
  throw Error("cannot find the Atlas model (tried " + list + "); pass --urdf");
}

void set_realtime_priority(int priority) {
  if (priority <= 0) return;
  sched_param param{};
  param.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &param) != 0)
    std::cerr << "robodyn: warning: cannot run at real-time priority (SCHED_FIFO " << priority
              << "): " << std::strerror(errno) << "; running at normal priority" << std::endl;
}

void pin_to_cpu(int cpu) {
  if (cpu < 0) return;
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  if (sched_setaffinity(0, sizeof set, &set) != 0)
    std::cerr << "robodyn: warning: cannot pin to CPU " << cpu << ": " << std::strerror(errno) << std::endl;
}

namespace {

using Clock = std::chrono::steady_clock;
volatile std::sig_atomic_t g_interrupted = 0;

// The in-process control cycle: the controller's own compute time at each tick.
class TimedController : public Controller<double> {
 public:
  TimedController(Controller<double>& inner, long expected_ticks) : inner_(&inner) { times_.reserve(expected_ticks + 16); }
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

// The LCM link as a digital controller: every tick exchanges state and command in lock step,
// and τ is held until the next tick (the same checks as PeriodicController).
class LockStepController : public Controller<double> {
 public:
  LockStepController(lcm::SimulatorLink& link, double period, int nv)
      : link_(&link), period_(period), held_(VecX<double>::Zero(nv)) {}
  double period() const override { return period_; }
  void tick(double t, MechanismState<double>& state) override {
    const auto start = Clock::now();
    if (!link_->tick(t, state, held_)) {
      failed_ = true;
      message_ = link_->message();
    }
    if (ticks_++ == 0) startup_s_ = std::chrono::duration<double>(Clock::now() - start).count();
    last_tick_ = t;
  }
  void compute(double t, MechanismState<double>&, VecX<double>& tau) override {
    const double slack = 1e-9 * (1.0 + std::abs(t));
    if (!failed_ && (ticks_ == 0 || t < last_tick_ - slack || t > last_tick_ + period_ + slack)) {
      failed_ = true;
      message_ = "LCM controller evaluated outside its current period (a tick was missed)";
    }
    tau = held_;
  }
  bool failed() const override { return failed_; }
  const char* message() const override { return message_.c_str(); }
  double startup_seconds() const { return startup_s_; }

 private:
  lcm::SimulatorLink* link_;
  double period_;
  VecX<double> held_;
  double last_tick_ = 0.0, startup_s_ = 0.0;
  long ticks_ = 0;
  bool failed_ = false;
  std::string message_;
};

// `robodyn balance-controller …` as a child process of this binary.
class ChildProcess {
 public:
  void start(const std::vector<std::string>& args) {
    std::error_code ec;
    const std::string exe = std::filesystem::read_symlink("/proc/self/exe", ec).string();
    if (ec) throw Error("cannot find this executable (/proc/self/exe) to start the controller process");
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(exe.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::cout.flush();
    pid_ = fork();
    if (pid_ < 0) throw Error("fork failed: cannot start the controller process");
    if (pid_ == 0) {
      execv(exe.c_str(), argv.data());
      _exit(127);
    }
  }
  /// The exit code (−signal if killed), waiting up to `seconds` and then terminating it.
  int wait(double seconds) {
    if (pid_ <= 0) return 0;
    const auto until = Clock::now() + std::chrono::duration<double>(seconds);
    int status = 0;
    while (waitpid(pid_, &status, WNOHANG) == 0) {
      if (Clock::now() > until) {
        kill(pid_, SIGTERM);
        waitpid(pid_, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -(WIFSIGNALED(status) ? WTERMSIG(status) : 1);
  }
  ~ChildProcess() {
    if (pid_ > 0) wait(0.0);
  }

 private:
  pid_t pid_ = -1;
};

nlohmann::json cycle_json(const lcm::CycleSummary& s) {
  return {{"min", s.min_us}, {"median", s.median_us}, {"p99", s.p99_us}, {"max", s.max_us}, {"count", s.count}};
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
  const int nv = scene.mechanism.nv();
  const double period = 1.0 / o.rate;
  const long expected_ticks = static_cast<long>(std::ceil(o.duration * o.rate)) + 1;

  std::unique_ptr<Controller<double>> local;
  std::unique_ptr<TimedController> timed;
  std::unique_ptr<PeriodicController<double>> periodic;
  std::unique_ptr<lcm::LcmTransport> transport;
  std::unique_ptr<lcm::SimulatorLink> link;
  std::unique_ptr<LockStepController> lockstep;
  ChildProcess child;
  Controller<double>* digital = nullptr;
  if (o.lcm_url.empty()) {
    local = make_balance_controller(o.controller, state, scene.contact);
    timed = std::make_unique<TimedController>(*local, expected_ticks);
    periodic = std::make_unique<PeriodicController<double>>(period, *timed, nv);
    digital = periodic.get();
  } else {
    if (o.spawn_controller) make_balance_controller(o.controller, state, scene.contact);  // a bad name fails here
    if (o.lcm_url.rfind("memq://", 0) == 0)
      throw Error("--lcm " + o.lcm_url + ": memq:// stays inside one process, so the controller process cannot "
                  "reach it; use udpm://239.255.76.67:7667?ttl=0 inside a private network namespace (docs/lcm.md), "
                  "or leave out --lcm to run the controller in-process");
    // Everything with a socket (LCM, the controller process) is made inside the private
    // network, which the thread then leaves, so the viewer below serves the host's 127.0.0.1.
    std::optional<lcm::PrivateMulticastNetwork> network;
    if (o.private_network) network.emplace();
    transport = std::make_unique<lcm::LcmTransport>(o.lcm_url);
    lcm::SimulatorLinkOptions lo;
    lo.period = period;
    lo.timeout_ms = o.timeout_ms;
    lo.expected_ticks = expected_ticks;
    link = std::make_unique<lcm::SimulatorLink>(*transport, scene.mechanism, lo);
    lockstep = std::make_unique<LockStepController>(*link, period, nv);
    digital = lockstep.get();
    if (o.spawn_controller)
      child.start({"balance-controller", "--lcm", o.lcm_url, "--controller", o.controller, "--urdf", urdf,
                   "--rt-priority", std::to_string(o.rt_priority), "--cpu", std::to_string(o.cpu)});
    if (network) network->leave();
  }
  PushOptions push;
  push.body = scene.mechanism.find_body("pelvis");
  push.force = Vec3<double>(o.push, 0, 0);
  push.start = o.push_time;
  push.duration = o.push_duration;
  PushDisturbance disturbed(digital, push);
  Controller<double>* controller = o.push != 0 ? &disturbed : digital;

  SimulationOptions<double> so;
  so.integrator = IntegratorKind::rk4;
  so.integrator_options.dt = o.dt > 0 ? o.dt : period / 2;
  so.contact = &scene.contact;
  so.sample_interval = 0.01;
  so.record = false;
  so.realtime_rate = o.realtime > 0 ? o.realtime : (o.view ? 1.0 : 0.0);
  StandingMonitor monitor(state, &scene.contact);
  const double com_target = center_of_mass(state).z();

  std::optional<viz::Visualizer> vis;
  std::optional<viz::MechanismVisualizer> robot;
  std::vector<double> anim_t;
  std::vector<Eigen::VectorXd> anim_q;
  auto last_frame = Clock::now();
  std::ostream& info = o.quiet ? std::cerr : std::cout;
  if (o.view) {
    viz::VisualizerOptions vo;
    if (o.port >= 0) vo.port = o.port;
    vis.emplace(vo);
    robot.emplace(scene.mechanism, *vis, "/" + scene.mechanism.name());
    vis->set_camera_target({0, 0, 0.8});
    vis->set_camera_position({2.8, 1.4, 1.3});
    robot->set_configuration(state);
    info << "viewer: " << vis->url() << std::endl;
  }
  g_interrupted = 0;
  auto old_int = std::signal(SIGINT, [](int) { g_interrupted = 1; });
  auto old_term = std::signal(SIGTERM, [](int) { g_interrupted = 1; });
  so.on_sample = [&](double t, MechanismState<double>& s) {
    monitor.update(s);
    if (robot) {
      if (anim_t.empty() || t - anim_t.back() >= 1.0 / 30.0 - 1e-9) {
        anim_t.push_back(t);
        anim_q.push_back(s.q());
      }
      if (Clock::now() - last_frame > std::chrono::milliseconds(16)) {
        last_frame = Clock::now();
        robot->set_configuration(s);
      }
    }
    return !g_interrupted;
  };
  const auto result = simulate<double>(state, o.duration, controller, so);
  int controller_exit = 0;
  if (link) {
    link->send_stop();
    controller_exit = child.wait(5.0);
  }

  const double startup = lockstep ? lockstep->startup_seconds() : 0.0;
  const double wall = std::max(result.wall_time - startup, 1e-9);
  const Vec3<double> com = center_of_mass(state);
  lcm::CycleSummary cycle = link ? link->cycle_summary() : timed->times().summary(period * 1e6);
  const long late = link ? link->late_commands() : 0;
  const double com_error = std::max(std::abs(monitor.com_height_max() - com_target), std::abs(monitor.com_height_min() - com_target));
  const bool standing = result.ok() && monitor.com_height_min() > com_target - 0.1;
  nlohmann::json doc = {
      {"mode", link ? "lcm" : "in-process"},
      {"lcm_url", o.lcm_url},
      {"private_network", link && o.private_network},
      {"controller", o.controller},
      {"urdf", urdf},
      {"rate", o.rate},
      {"dt", so.integrator_options.dt},
      {"duration", o.duration},
      {"final_time", result.final_time},
      {"controller_ticks", result.controller_ticks},
      {"com_height", {{"min", monitor.com_height_min()}, {"max", monitor.com_height_max()}, {"final", com.z()},
                      {"target", com_target}, {"max_error", com_error}}},
      {"final_speed", state.v().norm()},
      {"max_foot_slip", monitor.max_foot_slip()},
      {"control_cycle_us", cycle_json(cycle)},
      {"deadline_misses", cycle.deadline_misses + late},
      {"late_commands", late},
      {"commands_applied", link ? link->commands_applied() : static_cast<long>(result.controller_ticks)},
      {"rejected_commands", link ? link->rejected_commands() : 0},
      {"stale_commands", link ? link->stale_commands() : 0},
      {"push", {{"force", o.push}, {"start", o.push_time}, {"duration", o.push_duration}, {"body", "pelvis"}}},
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
    for (double us : (link ? link->cycle_times() : timed->times()).samples()) log << us << "\n";
    if (!log) throw Error("cannot write the control-cycle times to " + o.cycle_log);
    doc["cycle_log"] = o.cycle_log;
  }

  if (robot && anim_t.size() >= 2) {
    robot->set_configuration(state);
    vis->set_animation(robot->animation(anim_t, anim_q, 30.0));
    if (o.linger != 0.0) {
      info << "viewer: the run plays as an animation at " << vis->url() << (o.linger < 0 ? " (Ctrl-C to quit)" : "")
           << std::endl;
      const auto start = Clock::now();
      while (!g_interrupted && (o.linger < 0 || Clock::now() - start < std::chrono::duration<double>(o.linger)))
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    vis->flush();
  }
  std::signal(SIGINT, old_int);
  std::signal(SIGTERM, old_term);
  return doc;
}

}  // namespace robodyn::cli
