// Atlas in the browser: the URDF's visuals (OBJ meshes through package://), the nominal
// pose, then a squat animation played by the browser and a live wave streamed from C++.
// This is what `robodyn view <urdf>` serves. ROBODYN_EXAMPLE_SHORT=1 (as CTest sets) builds
// the scene and exits.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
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

  viz::Visualizer vis;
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
  vis.flush();
  return 0;
}
