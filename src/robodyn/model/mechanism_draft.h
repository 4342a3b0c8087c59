// MechanismDraft: the builder's inputs recovered from a built Mechanism, so that the editing
// operations (mechanism_editing.h) can change the structure and rebuild through
// MechanismBuilder, which validates the result. Internal to the model module.
#pragma once

#include <string>
#include <vector>

#include "robodyn/model/mechanism_builder.h"

namespace robodyn {

struct MechanismDraft {
  std::string name;
  Vec3<double> gravity{0.0, 0.0, -9.81};
  std::vector<Body> bodies;         ///< [0] is the world (its inertia: links merged into it)
  std::vector<JointSpec> joints;    ///< parent/child index `bodies`
  std::vector<Frame> frames;        ///< extra frames only (body frames are implicit)
  std::vector<Visual> visuals;
  std::vector<Collision> collisions;
  std::vector<LoopJoint> loop_joints;
  std::vector<MimicJoint> mimic_joints;  ///< kept by build() while both joints are in the draft
  bool strict_inertia = true;       ///< false when the source was built leniently

  /// The bodies, joints (fixed ones kept), frames, geometry and loop joints of `m`, in its
  /// topological order, so that build() of an unchanged draft reproduces `m`.
  static MechanismDraft from(const Mechanism& m);
  /// Validates through MechanismBuilder (fixed joints kept: they are the user's).
  Mechanism build() const;

  /// Index of a body / joint by name, or robodyn::Error with the closest names.
  int find_body(const std::string& body_name, const char* context) const;
  int find_joint(const std::string& joint_name, const char* context) const;
  /// The tree joint whose child is `body` (−1 for the world).
  int parent_joint(int body) const;
  /// `body` and every body below it.
  std::vector<char> subtree(int body) const;

  /// Gives `body` a new body frame whose pose in the old one is X_old_new: its inertia, its
  /// frames and geometry, the joints it is the parent of and the loop joints it takes part
  /// in are re-expressed so the physics does not change. (The joint it is the child of is
  /// the caller's: its motion defines the body frame.)
  void move_body_frame(int body, const Transform<double>& X_old_new);
  /// Drops the bodies with keep[b] == 0 and everything attached to them; renumbers.
  void keep_bodies(const std::vector<char>& keep);
  /// Makes tree joint `j` a loop joint and gives its child a floating joint to the world
  /// named `floating_name` (maximal coordinates for that body).
  void cut_joint(int j, const std::string& floating_name);
};

/// A loop-joint description of tree joint `spec` (body1 = parent, body2 = child).
LoopJoint loop_joint_from(const JointSpec& spec);

}  // namespace robodyn
