#include "robodyn/scenarios/live_playback.h"

#include <thread>

#include "robodyn/common/interrupt.h"

namespace robodyn::scenarios {

namespace {
viz::VisualizerOptions viewer_options(int port) {
  viz::VisualizerOptions vo;
  if (port >= 0) vo.port = port;
  return vo;
}
}  // namespace

LivePlayback::LivePlayback(const Mechanism& mechanism, MechanismState<double>& state, int port,
                           std::ostream& info)
    : vis_(viewer_options(port)),
      robot_(mechanism, vis_, "/" + mechanism.name()),
      info_(&info),
      last_frame_(std::chrono::steady_clock::now()) {
  vis_.set_camera_target({0, 0, 0.8});
  vis_.set_camera_position({2.8, 1.4, 1.3});
  robot_.set_configuration(state);
  info << "viewer: " << vis_.url() << std::endl;
}

void LivePlayback::on_sample(double t, MechanismState<double>& state) {
  if (anim_t_.empty() || t - anim_t_.back() >= 1.0 / 30.0 - 1e-9) {
    anim_t_.push_back(t);
    anim_q_.push_back(state.q());
  }
  const auto now = std::chrono::steady_clock::now();
  if (now - last_frame_ > std::chrono::milliseconds(16)) {
    last_frame_ = now;
    robot_.set_configuration(state);
  }
}

void LivePlayback::finish(MechanismState<double>& state, double linger) {
  if (anim_t_.size() < 2) return;
  robot_.set_configuration(state);
  vis_.set_animation(robot_.animation(anim_t_, anim_q_, 30.0));
  if (linger != 0.0) {
    *info_ << "viewer: the run plays as an animation at " << vis_.url()
           << (linger < 0 ? " (Ctrl-C to quit)" : "") << std::endl;
    const auto start = std::chrono::steady_clock::now();
    while (!interrupt_requested() && (linger < 0 || std::chrono::steady_clock::now() - start <
                                               std::chrono::duration<double>(linger)))
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  vis_.flush();
}

}  // namespace robodyn::scenarios
