// MechanismVisualizer: a Mechanism's visual geometry in a Visualizer scene, moved by
// MechanismState configurations, and trajectories turned into browser-side animations
// (MeshCatMechanisms.jl's role; its paths are flat, Drake's MeshcatVisualizer style).
//
// Scene layout under `prefix` (default "/robot"):
//   prefix/<body name>                   one node per moving body, pose X_WB (world)
//   prefix/<body name>/visual_<i>        URDF <visual> i of that body, pose X_BG, sent once
// set_configuration sends one set_transform per body: the world pose, so bodies are
// independent of each other in the tree.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "robodyn/dynamics/mechanism_state.h"
#include "robodyn/model/mechanism.h"
#include "robodyn/viz/animation.h"
#include "robodyn/viz/visualizer.h"

namespace robodyn::viz {

class MechanismVisualizer {
 public:
  /// Adds every visual of `mechanism` to `visualizer` (meshes are read from their resolved
  /// files; a visual whose mesh is missing or of an unsupported format is skipped and
  /// reported in warnings()). Both must outlive this object.
  MechanismVisualizer(const Mechanism& mechanism, Visualizer& visualizer, std::string prefix = "/robot");

  /// Sends the world pose of every body in `state` (one set_transform per moving body).
  void set_configuration(MechanismState<double>& state);
  /// Same, from a configuration vector q (size nq).
  void set_configuration(const Eigen::VectorXd& q);

  /// An animation of the trajectory (times[k], qs[k]) sampled at `fps`: q is linearly
  /// interpolated between samples (quaternions renormalized), every body keyed each frame.
  /// Throws robodyn::Error on mismatched sizes or decreasing times.
  Animation animation(const std::vector<double>& times, const std::vector<Eigen::VectorXd>& qs,
                      double fps = 30.0) const;

  /// Scene path of a body's node.
  std::string body_path(BodyId body) const;
  int visuals_shown() const { return visuals_shown_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  const Mechanism& mechanism_;
  Visualizer& visualizer_;
  std::string prefix_;
  MechanismState<double> state_;
  int visuals_shown_ = 0;
  std::vector<std::string> warnings_;
};

/// X as a column-major homogeneous 4 × 4 matrix.
Eigen::Matrix4d to_matrix(const Transform<double>& X);

}  // namespace robodyn::viz
