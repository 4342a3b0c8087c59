// `robodyn view <urdf>`: serve the robot in the browser viewer, in its nominal pose (Atlas's
// bent-knee stance; other robots at zero; floating bases at --height), with one slider per one-coordinate joint that re-poses it
// through the server. Runs until interrupted, or for --duration seconds.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "apps/robodyn/command_registry.h"
#include "apps/robodyn/model_options.h"
#include "apps/robodyn/option_validators.h"
#include "robodyn/common/interrupt.h"
#include "robodyn/dynamics/mechanism_state.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/standing.h"
#include "robodyn/viz/mechanism_visualizer.h"

namespace {

namespace viz = robodyn::viz;


struct ViewOptions {
  std::string urdf, host = "127.0.0.1";
  int port = -1;
  bool floating = false, json = false;
  double height = 0.85, duration = -1.0;
  std::vector<std::string> allow_origin;
  robodyn::cli::ModelReadOptions model;
};

void run_view(const ViewOptions& o) {
  const robodyn::Mechanism m = robodyn::mechanism_from_urdf(o.urdf, o.model.urdf(o.floating));
  robodyn::MechanismState<double> state(m);
  // Atlas (joints named as AtlasRobot.jl's) gets its nominal stance; other robots stay at zero.
  if (robodyn::set_atlas_nominal_configuration(state) == 0) state.set_zero();
  if (o.floating) state.mutable_q()[6] = o.height;
  std::mutex mutex;
  viz::VisualizerOptions vo;
  vo.host = o.host;
  vo.allowed_origins = o.allow_origin;
  if (o.port >= 0) vo.port = o.port;
  viz::MechanismVisualizer* robot_ptr = nullptr;
  vo.on_control = [&](std::string_view name, double value) {  // called on the server thread
    std::lock_guard lock(mutex);
    if (robot_ptr == nullptr) return;
    state.mutable_q()[m.joint(m.find_joint(std::string(name))).q_index] = value;
    robot_ptr->set_configuration(state);
  };
  viz::Visualizer vis(vo);
  viz::MechanismVisualizer robot(m, vis, "/" + m.name());
  for (const auto& w : robot.warnings()) std::cerr << "warning: " << w << "\n";
  // Frame the robot: look at the centre of its body origins from a distance set by their spread.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (int b = 1; b < m.num_bodies(); ++b) {
    lo = lo.cwiseMin(state.X_WB(b).p);
    hi = hi.cwiseMax(state.X_WB(b).p);
  }
  const Eigen::Vector3d centre = m.num_bodies() > 1 ? Eigen::Vector3d((lo + hi) / 2) : Eigen::Vector3d::Zero();
  const double size = std::max(0.5, m.num_bodies() > 1 ? (hi - lo).norm() : 1.0);
  vis.set_camera_target({centre.x(), centre.y(), centre.z()});
  vis.set_camera_position({centre.x() + 1.6 * size, centre.y() + 0.8 * size, centre.z() + 0.4 * size});
  {
    std::lock_guard lock(mutex);
    robot.set_configuration(state);
    for (const auto& joint : m.joints()) {
      if (joint.nq != 1) continue;
      const double lo = std::isfinite(joint.limits.position_lower[0]) ? joint.limits.position_lower[0] : -M_PI;
      const double hi = std::isfinite(joint.limits.position_upper[0]) && joint.limits.position_upper[0] > lo
                            ? joint.limits.position_upper[0] : lo + 2 * M_PI;
      vis.add_slider(joint.name, lo, hi, 0.01, std::clamp(state.q()[joint.q_index], lo, hi));
    }
    robot_ptr = &robot;
  }
  if (o.json) {
    std::cout << nlohmann::json{{"url", vis.url()}, {"bodies", m.num_bodies()},
                                {"visuals", robot.visuals_shown()}}.dump() << std::endl;
  } else {
    std::cout << m.name() << " (" << robot.visuals_shown() << " visuals): open " << vis.url()
              << "  (Ctrl-C to quit)" << std::endl;
  }
  const auto start = std::chrono::steady_clock::now();
  while (!robodyn::interrupt_requested() && (o.duration < 0 || std::chrono::steady_clock::now() - start < std::chrono::duration<double>(o.duration)))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::lock_guard lock(mutex);
  robot_ptr = nullptr;
}

void setup_view(CLI::App& app) {
  static ViewOptions o;
  auto* cmd = app.add_subcommand("view", "Show a URDF model in the browser viewer, with joint sliders");
  cmd->add_option("urdf", o.urdf, "URDF file")->required();
  robodyn::cli::add_model_read_options(cmd, o.model);
  cmd->add_option("--port", o.port, "Port (default: first free from 7000; 0: any free port)")->check(robodyn::cli::tcp_port(true));
  cmd->add_option("--host", o.host, "Interface to bind (default 127.0.0.1: this machine only)");
  cmd->add_option("--allow-origin", o.allow_origin,
                  "Also accept pages from this origin (scheme://host:port; repeatable; '*' = any). By default only "
                  "this viewer's own page on 127.0.0.1/localhost/[::1] (or --host) may connect (docs/viz.md)");
  cmd->add_flag("--floating", o.floating, "Attach the root link by a floating joint");
  cmd->add_option("--height", o.height, "Height of a floating root [m]")->check(robodyn::cli::finite_range(-1e3, 1e3, "m"));
  cmd->add_option("--duration", o.duration, "Serve for this many seconds, then exit (default: until Ctrl-C)")
      ->check(robodyn::cli::duration_seconds());
  cmd->add_flag("--json", o.json, "Print the URL as one JSON document");
  cmd->callback([] { run_view(o); });
}

const robodyn::cli::RegisterCommand reg{"view", &setup_view};

}  // namespace
