// StateMap: maps the coordinates (q, v) of one or more source mechanisms to those of a
// mechanism edited from them (mechanism_editing.h), where the edit defines it:
//   * a joint kept (same name, type, bodies) copies its coordinates;
//   * a joint reversed by re-rooting (revolute/prismatic, axis negated) copies them too:
//     q' = q and v' = v for the reversed motion;
//   * a floating joint whose bodies exist in a source gets their relative pose and twist by
//     forward kinematics of the source (maximal coordinates, re-rooting, cut joints);
//   * anything else (a joint whose type was replaced) starts at its zero configuration and
//     is listed in undetermined_joints().
// With several sources (attach) the source vectors are stacked: [q₁; q₂], [v₁; v₂].
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "robodyn/model/mechanism.h"

namespace robodyn {

class StateMap {
 public:
  int source_nq() const { return source_nq_; }
  int source_nv() const { return source_nv_; }
  int target_nq() const { return static_cast<int>(q_zero_.size()); }
  int target_nv() const { return target_nv_; }
  /// Joints of the edited mechanism whose coordinates the map cannot derive.
  const std::vector<std::string>& undetermined_joints() const { return undetermined_; }

  /// (q, v) of the source(s) → (q, v) of the edited mechanism. Sizes are checked
  /// (robodyn::Error); quaternions in q must be normalized.
  void apply(const VecX<double>& q_source, const VecX<double>& v_source, VecX<double>& q_target,
             VecX<double>& v_target) const;

  /// How a source is named in the target: its names carry `prefix`.
  struct Source {
    const Mechanism* mechanism;
    std::string prefix;
  };
  /// A target body that is not the same-named source body, or whose body frame moved:
  /// its frame sits at X_source_target in source body `body` of source `source`.
  struct BodyOverride {
    std::string target_body;
    int source = 0;
    BodyId body = 0;
    Transform<double> X_source_target;
  };
  /// Derives the map from names (see the file comment).
  static StateMap derive(const std::vector<Source>& sources, const Mechanism& target,
                         const std::vector<BodyOverride>& overrides = {});

 private:
  struct Copy {
    int src_q, dst_q, nq, src_v, dst_v, nv;
  };
  struct Pose {  // floating target joint from source forward kinematics
    int source;
    BodyId parent, child;
    Transform<double> X_parent, X_child;  // target body frames in the source bodies
    int dst_q, dst_v;
  };
  std::vector<std::shared_ptr<const Mechanism>> sources_;
  std::vector<int> q_offset_, v_offset_;
  int source_nq_ = 0, source_nv_ = 0, target_nv_ = 0;
  VecX<double> q_zero_;
  std::vector<Copy> copies_;
  std::vector<Pose> poses_;
  std::vector<std::string> undetermined_;
};

/// World poses and world twists (world coordinates about the world origin) of every body
/// of `m` at (q, v), by a pass over the tree (no MechanismState: the model layer's own).
void body_poses_and_twists(const Mechanism& m, const VecX<double>& q, const VecX<double>& v,
                           std::vector<Transform<double>>& X_WB, std::vector<Motion<double>>& V_WB);

}  // namespace robodyn
