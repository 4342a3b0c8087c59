// Atlas in the browser: the URDF's visuals (OBJ meshes through package://), the nominal
// pose, a squat animation played by the browser, a wave streamed from C++, then one panel
// slider per joint that moves the robot through the server (what `robodyn view <urdf>`
// serves). ROBODYN_EXAMPLE_SHORT=1 (as CTest sets) builds the scene and exits.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <mutex>
#include <thread>

#include "robodyn/dynamics/mechanism_state.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/viz/mechanism_visualizer.h"

namespace viz = robodyn::viz;

int main(int argc, char** argv) {
  const bool short_run = std::getenv("ROBODYN_EXAMPLE_SHORT") != nullptr;
  const std::string urdf = argc > 1 ? argv[1] : "models/atlas/atlas.urdf";

  robodyn::UrdfMechanismOptions options;
  options.floating = true;  // pelvis on a floating joint: q = [qw qx qy qz px py pz, joints]
  const robodyn::Mechanism atlas = robodyn::mechanism_from_urdf(urdf, options);

  // Slider moves arrive on the server thread; they update a shared configuration.
  std::mutex mutex;
  std::function<void(std::string_view, double)> on_slider;
  viz::VisualizerOptions vis_options;
  vis_options.on_control = [&](std::string_view name, double value) {
    std::lock_guard lock(mutex);
    if (on_slider) on_slider(name, value);
  };
  viz::Visualizer vis(vis_options);
  viz::MechanismVisualizer robot(atlas, vis, "/atlas");
  for (const auto& w : robot.warnings()) std::cerr << "warning: " << w << '\n';
  std::cout << "Atlas (" << robot.visuals_shown() << " visuals) at " << vis.url() << std::endl;
  vis.set_camera_target({0, 0, 0.9});
  vis.set_camera_position({2.5, 1.2, 1.4});

  // Nominal pose: identity orientation, pelvis 0.95 m above the ground.
  robodyn::MechanismState<double> state(atlas);
  state.set_zero();
  state.mutable_q()[6] = 0.95;
  robot.set_configuration(state);

  // A 2 s squat as a browser-side animation: knees and hips bend, the pelvis drops.
  auto q_of = [&](double depth) {
    Eigen::VectorXd q = state.q();
    q[6] = 0.95 - 0.25 * depth;
    for (const char* joint : {"l_leg_kny", "r_leg_kny"})
      q[atlas.joint(atlas.find_joint(joint)).q_index] = 1.2 * depth;
    for (const char* joint : {"l_leg_hpy", "r_leg_hpy", "l_leg_aky", "r_leg_aky"})
      q[atlas.joint(atlas.find_joint(joint)).q_index] = -0.6 * depth;
    return q;
  };
  std::vector<double> times;
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k <= 20; ++k) {
    times.push_back(0.1 * k);
    qs.push_back(q_of(0.5 - 0.5 * std::cos(M_PI * k / 10.0)));
  }
  viz::Animation squat = robot.animation(times, qs, 30.0);
  squat.options.loop_mode = viz::LoopMode::repeat;
  squat.options.repetitions = 1000;
  vis.set_animation(squat);
  if (short_run) return 0;

  std::this_thread::sleep_for(std::chrono::seconds(20));
  // Then stream configurations at 60 Hz from C++: the right arm waves for 30 s.
  vis.set_animation(viz::Animation());
  const auto shoulder = atlas.joint(atlas.find_joint("r_arm_shx")).q_index;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < 30 * 60; ++k) {
    state.mutable_q()[shoulder] = 1.2 + 0.4 * std::sin(k / 10.0);
    robot.set_configuration(state);
    std::this_thread::sleep_until(start + std::chrono::microseconds(16667 * (k + 1)));
  }

  // Finally, one slider per 1-dof joint: dragging one re-poses the robot in every browser.
  {
    std::lock_guard lock(mutex);
    for (const auto& joint : atlas.joints()) {
      if (joint.nq != 1) continue;
      const auto& lower = joint.limits.position_lower;
      const auto& upper = joint.limits.position_upper;
      const double lo = !lower.empty() && std::isfinite(lower[0]) ? lower[0] : -M_PI;
      const double hi = !upper.empty() && std::isfinite(upper[0]) && upper[0] > lo ? upper[0] : lo + 2 * M_PI;
      vis.add_slider(joint.name, lo, hi, 0.01, std::clamp(state.q()[joint.q_index], lo, hi));
    }
    on_slider = [&](std::string_view name, double value) {
      state.mutable_q()[atlas.joint(atlas.find_joint(std::string(name))).q_index] = value;
      robot.set_configuration(state);
    };
  }
  std::cout << "drag the joint sliders in the page; Ctrl-C to quit" << std::endl;
  std::this_thread::sleep_for(std::chrono::minutes(10));
  return 0;
}
