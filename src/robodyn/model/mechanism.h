// Mechanism: the structure and parameters of a robot (docs/design.md#model-state-and-result). Built and validated once
// by MechanismBuilder, immutable afterwards: every accessor is const and only the builder
// can construct one. The tree is flattened in topological order: body 0 is the world, body
// i > 0 hangs from tree joint i − 1, and parent_body(i) < i.
#pragma once

#include <string>
#include <vector>

#include "robodyn/model/geometry.h"
#include "robodyn/model/joint.h"

namespace robodyn {

struct Body {
  std::string name;
  SpatialInertia<double> inertia;  ///< in the body frame (merged fixed children included)
  JointId joint = -1;              ///< tree joint whose child this is (−1 for the world)
};

class Mechanism {
 public:
  const std::string& name() const { return name_; }
  int num_bodies() const { return static_cast<int>(bodies_.size()); }  ///< world included
  int num_joints() const { return static_cast<int>(joints_.size()); }  ///< tree joints
  int nq() const { return nq_; }
  int nv() const { return nv_; }

  const std::vector<Body>& bodies() const { return bodies_; }
  const std::vector<Joint>& joints() const { return joints_; }
  const Body& body(BodyId id) const { return bodies_.at(id); }
  const Joint& joint(JointId id) const { return joints_.at(id); }
  /// The floating joint that connects the tree to the world, when the model has a floating
  /// base (joint 0, a floating joint from the world); nullptr otherwise. Its q is
  /// [quaternion w x y z; position], its v [ω; v] in the base's frame.
  const Joint* floating_base() const {
    if (joints_.empty() || joints_[0].type != JointType::floating || joints_[0].parent != 0) return nullptr;
    return &joints_[0];
  }
  BodyId parent_body(BodyId id) const { return parent_[id]; }
  const std::vector<BodyId>& parent_bodies() const { return parent_; }  ///< −1 for the world
  /// Body frames first (frame id == body id), then extra frames.
  const std::vector<Frame>& frames() const { return frames_; }
  const Frame& frame(FrameId id) const { return frames_.at(id); }
  const std::vector<LoopJoint>& loop_joints() const { return loop_joints_; }
  /// URDF <mimic> couplings, enforced as constraints together with the loop joints.
  const std::vector<MimicJoint>& mimic_joints() const { return mimic_joints_; }
  const std::vector<Visual>& visuals() const { return visuals_; }
  const std::vector<Collision>& collisions() const { return collisions_; }
  const Vec3<double>& gravity() const { return gravity_; }  ///< [m/s²] in the world

  /// Look-ups by name: the id, or robodyn::Error listing the closest names.
  BodyId find_body(const std::string& name) const;
  JointId find_joint(const std::string& name) const;
  FrameId find_frame(const std::string& name) const;

  /// Names of every q and v coordinate (joint.h documents the pattern).
  const std::vector<std::string>& q_names() const { return q_names_; }
  const std::vector<std::string>& v_names() const { return v_names_; }

  /// Per velocity coordinate: the body it moves and the previous coordinate on the path to
  /// the root (−1 at the root). Ancestors of coordinate k: k, parent_dof(k), … — the
  /// sparsity pattern of the mass matrix (Featherstone 2005).
  const std::vector<int>& dof_parent() const { return dof_parent_; }
  const std::vector<BodyId>& dof_body() const { return dof_body_; }
  /// The same paths as flat lists: coordinate k's ancestors, k first, are
  /// dof_ancestors()[dof_ancestor_offsets()[k] .. dof_ancestor_offsets()[k + 1]).
  const std::vector<int>& dof_ancestors() const { return dof_ancestors_; }
  const std::vector<int>& dof_ancestor_offsets() const { return dof_ancestor_offsets_; }
  /// Per body (index = BodyId, entry 0 unused): first velocity / position coordinate and
  /// the number of velocity coordinates of the body's tree joint — flat arrays for the
  /// inner loops of the algorithms.
  const std::vector<int>& body_v_index() const { return body_v_index_; }
  const std::vector<int>& body_q_index() const { return body_q_index_; }
  const std::vector<int>& body_nv() const { return body_nv_; }
  /// Tree joints grouped by type, so algorithms loop without per-joint dispatch.
  const std::vector<JointId>& joints_of_type(JointType type) const {
    return by_type_[static_cast<int>(type)];
  }

  double total_mass() const;
  /// Warnings collected while building (e.g. physically invalid inertias in lenient mode).
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  friend class MechanismBuilder;
  Mechanism() = default;

  std::string name_;
  std::vector<Body> bodies_;
  std::vector<BodyId> parent_;
  std::vector<Joint> joints_;
  std::vector<Frame> frames_;
  std::vector<LoopJoint> loop_joints_;
  std::vector<MimicJoint> mimic_joints_;
  std::vector<Visual> visuals_;
  std::vector<Collision> collisions_;
  Vec3<double> gravity_{0.0, 0.0, -9.81};
  int nq_ = 0, nv_ = 0;
  std::vector<std::string> q_names_, v_names_;
  std::vector<int> dof_parent_;
  std::vector<BodyId> dof_body_;
  std::vector<int> body_v_index_, body_q_index_, body_nv_;
  std::vector<int> dof_ancestors_, dof_ancestor_offsets_;
  std::vector<JointId> by_type_[6];
  std::vector<std::string> warnings_;
};

}  // namespace robodyn
