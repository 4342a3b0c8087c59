// Live viewer playback of a run: the robot's configuration streamed to the browser viewer at
// most every 16 ms while simulating, a 30 fps animation of the whole run kept, and after the
// run the animation served for a while (or until Ctrl-C).
#pragma once

#include <chrono>
#include <ostream>
#include <vector>

#include "robodyn/viz/mechanism_visualizer.h"

namespace robodyn::scenarios {

class LivePlayback {
 public:
  /// Serves on 127.0.0.1 (port < 0: the viewer's default; 0: any free port), shows `state` and
  /// prints the URL on `info`.
  LivePlayback(const Mechanism& mechanism, MechanismState<double>& state, int port,
               std::ostream& info);
  /// At every simulation sample.
  void on_sample(double t, MechanismState<double>& state);
  /// After the run: the final state, the animation, then serves it for `linger` seconds (−1:
  /// until *interrupted becomes non-zero; 0: not at all).
  /// Lingers until SIGINT/SIGTERM (common/interrupt.h) or `linger` seconds (< 0: forever).
  void finish(MechanismState<double>& state, double linger);
  std::string url() const { return vis_.url(); }

 private:
  viz::Visualizer vis_;
  viz::MechanismVisualizer robot_;
  std::ostream* info_;
  std::vector<double> anim_t_;
  std::vector<Eigen::VectorXd> anim_q_;
  std::chrono::steady_clock::time_point last_frame_;
};

}  // namespace robodyn::scenarios
