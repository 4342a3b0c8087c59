// Editing a Mechanism (RigidBodyDynamics.jl's attach!, remove_joint!, replace_joint!,
// submechanism, maximal_coordinates; docs/editing.md). Every operation takes the original by
// const reference and returns a new Mechanism rebuilt and validated by MechanismBuilder
// (fixed joints are kept as they are); errors are robodyn::Error naming the missing body or
// joint with the closest names. An optional StateMap* receives the map from the original's
// (q, v) to the edited mechanism's where the edit defines one (state_map.h).
#pragma once

#include <optional>
#include <string>

#include "robodyn/model/mechanism.h"
#include "robodyn/model/state_map.h"

namespace robodyn {

struct AttachOptions {
  /// Pose of the attached mechanism's world frame in the host body's frame.
  Transform<double> X_BW;
  /// Prepended to every name of the attached mechanism (bodies, joints, frames, geometry,
  /// loop joints). With an empty prefix a clash is an error that says so.
  std::string prefix;
  /// Replaces the type of the attached mechanism's root joint (it must have exactly one
  /// joint from its world), e.g. a robot's floating base bolted to a cart: fixed.
  std::optional<JointType> root_joint_type;
  Vec3<double> root_joint_axis = Vec3<double>::UnitZ();  ///< for a revolute/prismatic/planar root
};

/// `child` attached to body `body` of `parent`: the child's world becomes rigidly fixed to the
/// body at X_BW (its merged inertia, frames and geometry move onto the body; its root joints
/// hang from the body). The state map's source is [parent's q; child's q] (v likewise).
Mechanism attach(const Mechanism& parent, const std::string& body, const Mechanism& child,
                 const AttachOptions& options = {}, StateMap* map = nullptr);

enum class JointRemoval {
  subtree,     ///< the joint's child and every body below it go too
  loop_joint,  ///< the joint becomes a loop joint; its child gets a floating joint to the world
};

/// Without tree joint `joint` (see JointRemoval).
Mechanism remove_joint(const Mechanism& m, const std::string& joint, JointRemoval how = JointRemoval::subtree,
                       StateMap* map = nullptr);

/// Tree joint `joint` with another type (same name, bodies and pose). `axis` is used by
/// revolute, prismatic and planar types (default: the joint's own axis); limits are reset.
Mechanism replace_joint(const Mechanism& m, const std::string& joint, JointType type,
                        std::optional<Vec3<double>> axis = std::nullopt, StateMap* map = nullptr);

/// The subtree below body `root` as a mechanism of its own: `root` becomes its world (its
/// name stays as a frame there); gravity is kept as given in the original world. Loop
/// joints with both bodies in the subtree are kept.
Mechanism submechanism(const Mechanism& m, const std::string& root, StateMap* map = nullptr);

/// The tree re-rooted at `body`: it gets a floating joint "<body>_to_world" and the joints on
/// the path from the old root are reversed (revolute and prismatic axes negated, q and v
/// unchanged); each reversed joint's new child takes the joint's frame as its body frame,
/// with its inertia, frames, geometry and joints re-expressed there. The old root joint is
/// dropped if floating, else it becomes a loop joint to the world (a fixed base stays fixed).
Mechanism reroot(const Mechanism& m, const std::string& body, StateMap* map = nullptr);

/// Maximal coordinates: every body gets a floating joint "<body>_to_world" (a floating joint
/// from the world is kept) and every other tree joint becomes a loop joint of the same name.
/// The state map is forward kinematics.
Mechanism maximal_coordinates(const Mechanism& m, StateMap* map = nullptr);

}  // namespace robodyn
