// `robodyn simulate <urdf>`: simulates a robot with soft contact on flat ground under no
// control or a PD hold of its nominal pose (with the stance feed-forward), and prints a
// summary: steps, real-time factor, energy change, CoM height range, foot slip, status.
#include <unistd.h>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "apps/robodyn/command_registry.h"
#include "apps/robodyn/exit_codes.h"
#include "apps/robodyn/model_options.h"
#include "apps/robodyn/option_validators.h"
#include "robodyn/common/interrupt.h"
#include "robodyn/dynamics/loop_constraints.h"
#include "robodyn/dynamics/momentum.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/model/urdf_parser.h"
#include "robodyn/sim/sim.h"
#include "robodyn/viz/mechanism_visualizer.h"

#include <thread>

namespace {

using namespace robodyn;
using json = nlohmann::json;

struct SimulateOptions {
  std::string urdf;
  cli::ModelReadOptions model;
  double duration = 10.0;
  double dt = 3e-3;
  std::string integrator = "rk4";
  std::string controller = "none";
  bool ground = false;
  std::string contact = "auto";
  bool floating = false;
  std::string record;
  double sample = 0.01;
  double realtime = 0.0;
  double control_rate = 0.0;
  double abs_tol = 1e-4, rel_tol = 1e-4;
  bool json = false;
  bool view = false;           // serve the run in the browser viewer
  int port = -1;               // viewer port (−1: first free from 7000)
  double linger = -1.0;        // after the run, keep serving this long [s] (−1: until Ctrl-C)
};

double energy(MechanismState<double>& s) { return kinetic_energy(s) + gravitational_potential_energy(s); }

// A model with loop joints starts on its constraint manifold: the loop-closure projection
// (Levenberg–Marquardt on the loop errors, v = 0) from the start configuration. Starting
// with open loops, the Baumgarte terms yank the mechanism shut and the run diverges.
void close_loops_before_start(MechanismState<double>& state, const std::string& urdf) {
  if (state.mechanism().loop_joints().empty()) return;
  const LoopClosureReport r = close_loops_report(state, 1e-10, 200);
  if (!r.converged)
    throw Error(urdf + ": the loops do not close from the start configuration (residual " +
                std::to_string(r.residual) + ", worst loop joint '" + r.worst_loop_joint +
                "'); expected a closable mechanism");
}

// Each floating body's final origin (world) and its speed: the summary of a scene of objects.
json floating_bodies(MechanismState<double>& state) {
  json bodies = json::object();
  const Mechanism& m = state.mechanism();
  for (const Joint& j : m.joints()) {
    if (j.type != JointType::floating) continue;
    const Vec3<double> p = state.X_WB(j.child).p;
    const Motion<double>& V = state.world_twists()[j.child];
    bodies[m.body(j.child).name] = {{"position", {p.x(), p.y(), p.z()}}, {"speed", (V.lin + V.ang.cross(p)).norm()}};
  }
  return bodies;
}

void run_simulate(const SimulateOptions& o) {
  // A scene whose root is the world (objects on their own floating joints) stays as written;
  // a robot gets a floating base on the ground.
  const UrdfDocument doc = parse_urdf_file(o.urdf, o.model.urdf(false).parse);
  const bool scene = doc.root_link_name == "world";
  const bool floating = (o.floating || o.ground) && !scene;
  const Mechanism m = mechanism_from_urdf_document(doc, o.model.urdf(floating));
  std::optional<SoftContact> contact;
  if (o.ground)
    contact.emplace(contact_from_model(m, contact_geometry_from_name(o.contact), {HalfSpace::ground()}, atlas_contact_model()));
  MechanismState<double> state(m);
  const int atlas_joints = set_atlas_nominal_configuration(state);
  if (atlas_joints == 0) state.set_zero();
  close_loops_before_start(state, o.urdf);
  if (contact) {
    state.resize_s(contact->num_states());
    if (!scene) place_on_ground(state, *contact);
  }
  std::unique_ptr<PdHoldController> pd;
  if (o.controller == "pd-hold") pd = std::make_unique<PdHoldController>(make_pd_hold(state, contact ? &*contact : nullptr));
  else if (o.controller != "none") throw Error("--controller '" + o.controller + "'; expected none or pd-hold");
  // A digital controller: zero-order hold at --control-rate Hz.
  std::unique_ptr<PeriodicController<double>> periodic;
  if (pd && o.control_rate > 0) periodic = std::make_unique<PeriodicController<double>>(1.0 / o.control_rate, *pd, m.nv());
  Controller<double>* controller = periodic ? static_cast<Controller<double>*>(periodic.get()) : pd.get();

  SimulationOptions<double> options;
  options.integrator = integrator_kind_from_name(o.integrator);
  options.integrator_options.dt = o.dt;
  options.integrator_options.abs_tol = o.abs_tol;
  options.integrator_options.rel_tol = o.rel_tol;
  options.contact = contact ? &*contact : nullptr;
  options.sample_interval = o.sample;
  options.record = false;
  options.realtime_rate = o.realtime;
  std::unique_ptr<TrajectoryWriter> writer;
  if (!o.record.empty()) writer = std::make_unique<TrajectoryWriter>(o.record, m, static_cast<int>(state.s().size()));
  StandingMonitor monitor(state, options.contact);
  // The viewer: live poses at ≤ 60 Hz of wall time while simulating, then the whole run as a
  // browser-side animation (replayed to browsers that connect later).
  std::optional<viz::Visualizer> vis;
  std::optional<viz::MechanismVisualizer> robot;
  std::vector<double> anim_t;
  std::vector<Eigen::VectorXd> anim_q;
  auto last_frame = std::chrono::steady_clock::now();
  if (o.view) {
    viz::VisualizerOptions vo;
    if (o.port >= 0) vo.port = o.port;
    vis.emplace(vo);
    robot.emplace(m, *vis, "/" + m.name());
    vis->set_camera_target({0, 0, 0.8});
    vis->set_camera_position({2.8, 1.4, 1.3});
    robot->set_configuration(state);
    (o.json ? std::cerr : std::cout) << "viewer: " << vis->url() << std::endl;
  }
  const double e0 = energy(state);
  const bool progress = isatty(STDERR_FILENO) && !o.json;
  auto last_print = std::chrono::steady_clock::now();
  options.on_sample = [&](double t, MechanismState<double>& s) {
    monitor.update(s);
    if (writer) writer->write(t, s.q(), s.v(), s.s());
    if (robot) {
      if (anim_t.empty() || t - anim_t.back() >= 1.0 / 30.0 - 1e-9) {
        anim_t.push_back(t);
        anim_q.push_back(s.q());
      }
      if (std::chrono::steady_clock::now() - last_frame > std::chrono::milliseconds(16)) {
        last_frame = std::chrono::steady_clock::now();
        robot->set_configuration(s);
      }
    }
    if (progress && std::chrono::steady_clock::now() - last_print > std::chrono::milliseconds(250)) {
      last_print = std::chrono::steady_clock::now();
      const int filled = static_cast<int>(40 * t / std::max(o.duration, 1e-12));
      std::cerr << "\r[" << std::string(filled, '#') << std::string(40 - filled, ' ') << "] " << std::fixed
                << std::setprecision(2) << t << " / " << o.duration << " s" << std::flush;
    }
    return true;
  };
  const auto result = simulate<double>(state, o.duration, controller, options);
  if (writer) writer->finish();  // before the summary claims the file: a full disk throws here
  if (progress) std::cerr << "\r" << std::string(64, ' ') << "\r";
  const double rtf = result.wall_time > 0 ? result.final_time / result.wall_time : 0.0;
  const double drift = energy(state) - e0;
  json summary = {{"urdf", o.urdf}, {"integrator", integrator_name(options.integrator)}, {"dt", o.dt},
              {"controller", o.controller}, {"control_rate", o.control_rate},
              {"controller_ticks", result.controller_ticks}, {"ground", o.ground},
              {"contact_points", contact ? contact->points().size() : 0},
              {"contact_shapes", contact ? contact->shapes().size() : 0}, {"final_time", result.final_time},
              {"steps", result.steps}, {"rejected_steps", result.rejected_steps},
              {"evaluations", result.evaluations}, {"wall_time", result.wall_time}, {"real_time_factor", rtf},
              {"energy_drift", drift}, {"com_height_min", monitor.com_height_min()},
              {"com_height_max", monitor.com_height_max()}, {"com_max_deviation", monitor.com_max_deviation()},
              {"max_foot_slip", monitor.max_foot_slip()}, {"status", simulation_status_name(result.status)},
              {"message", result.message}};
  if (!o.record.empty()) summary["record"] = o.record;
  summary["bodies"] = floating_bodies(state);
  if (o.json) {
    std::cout << summary.dump(2) << "\n";
  } else {
    std::cout << std::setprecision(6) << m.name() << ": simulated " << result.final_time << " s with "
              << integrator_name(options.integrator) << " (dt " << o.dt << " s), controller " << o.controller
              << (periodic ? " at " + std::to_string(static_cast<int>(o.control_rate)) + " Hz" : std::string())
              << (contact ? ", ground with " + std::to_string(contact->points().size()) + " contact points and " +
                                std::to_string(contact->shapes().size()) + " shapes"
                          : "")
              << "\n  steps " << result.steps << " (" << result.evaluations << " dynamics evaluations"
              << (result.rejected_steps ? ", " + std::to_string(result.rejected_steps) + " rejected" : "")
              << "), wall time " << result.wall_time << " s, real-time factor " << rtf << "x\n  energy change "
              << drift << " J, CoM height " << monitor.com_height_min() << " .. " << monitor.com_height_max()
              << " m (largest deviation " << monitor.com_max_deviation() << " m), max foot slip "
              << monitor.max_foot_slip() << " m\n  status " << simulation_status_name(result.status) << "\n";
    if (writer) std::cout << "  recorded " << writer->samples() << " samples to " << o.record << "\n";
  }
  if (robot && anim_t.size() >= 2) {
    robot->set_configuration(state);
    viz::Animation animation = robot->animation(anim_t, anim_q, 30.0);
    vis->set_animation(animation);
    if (o.linger != 0.0) {
      (o.json ? std::cerr : std::cout) << "viewer: the run plays as an animation at " << vis->url()
                                       << (o.linger < 0 ? " (Ctrl-C to quit)" : "") << std::endl;
      const auto start = std::chrono::steady_clock::now();
      while (!interrupt_requested() && (o.linger < 0 || std::chrono::steady_clock::now() - start < std::chrono::duration<double>(o.linger)))
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    vis->flush();
  }
  if (result.status == SimulationStatus::interrupted) throw cli::ExitWith(cli::interrupted_exit_code());
  if (!result.ok()) cli::fail_after_output(result.message);
}

void setup_simulate(CLI::App& app) {
  static SimulateOptions o;
  auto* cmd = app.add_subcommand("simulate", "Simulate a robot with soft ground contact and an optional PD hold");
  cmd->add_option("urdf", o.urdf, "URDF file")->required()->check(CLI::ExistingFile);
  cli::add_model_read_options(cmd, o.model);
  cmd->add_option("--duration", o.duration, "Simulated time [s]")->check(cli::duration_seconds());
  cmd->add_option("--dt", o.dt, "Step [s] (first trial step for dopri5)")->check(cli::positive_up_to(1.0, "s"));
  cmd->add_option("--integrator", o.integrator, "rk4, mk4 (Munthe-Kaas RK4), dopri5 (adaptive) or ros2 (stiff Rosenbrock)");
  cmd->add_option("--controller", o.controller, "none or pd-hold (nominal pose + gravity feed-forward)");
  cmd->add_option("--control-rate", o.control_rate, "Run the controller digitally at this rate [Hz] (0: continuous)")
      ->check(cli::rate_hz(true));
  cmd->add_flag("--ground", o.ground,
                "Flat ground z = 0 in contact with the model's collision geometry (implies --floating unless the root link is 'world')");
  cmd->add_option("--contact", o.contact,
                  "With --ground: auto (the zero-radius collision spheres if any, else the sphere, box, capsule and "
                  "cylinder collisions), points, shapes or all");
  cmd->add_flag("--floating", o.floating, "Attach the root link by a floating joint");
  cmd->add_option("--record", o.record, "Write the trajectory: FILE.csv (CSV) or any other name (JSON lines)");
  cmd->add_option("--sample", o.sample, "Sampling interval of the record and the summary [s]")->check(cli::positive_up_to(1e6, "s"));
  cmd->add_option("--realtime", o.realtime, "Pace to this multiple of real time (1 = real time; 0 = as fast as possible)")
      ->expected(0, 1)
      ->default_str("0")
      ->check(cli::realtime_factor());
  cmd->add_option("--abs-tol", o.abs_tol, "dopri5 absolute tolerance")->check(cli::positive_up_to(1.0));
  cmd->add_option("--rel-tol", o.rel_tol, "dopri5 relative tolerance")->check(cli::finite_range(0.0, 1.0));
  cmd->add_flag("--json", o.json, "Print the summary as one JSON document");
  cmd->add_flag("--view", o.view, "Show the run live in the browser viewer (prints its URL; paces to real time unless --realtime is given)");
  cmd->add_option("--port", o.port, "Viewer port (default: first free from 7000; 0: any free port)")
      ->check(cli::tcp_port(true));
  cmd->add_option("--linger", o.linger, "With --view: keep serving the run's animation this many seconds afterwards (default: until Ctrl-C)")
      ->check(cli::finite_range(-1.0, 1e7, "s"));
  cmd->callback([cmd] {
    if (cmd->count("--realtime") && o.realtime == 0.0) o.realtime = 1.0;
    if (o.view && !cmd->count("--realtime")) o.realtime = 1.0;
    if (o.integrator != "dopri5") cli::require_step_budget("--dt", o.dt, o.duration);
    if (o.control_rate > 0) cli::require_step_budget("--control-rate period", 1.0 / o.control_rate, o.duration);
    cli::require_step_budget("--sample", o.sample, o.duration);
    run_simulate(o);
  });
}

const robodyn::cli::RegisterCommand reg{"simulate", &setup_simulate};

}  // namespace
