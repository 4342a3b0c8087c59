// MechanismBuilder: the only way to make a Mechanism (docs/design.md#model-state-and-result, builder → validate →
// immutable). Add bodies, joints, frames and geometry in any order, then build():
// validation (one tree rooted at the world, unique names, the physics checks of
// mechanism_physics.h), optional merging of fixed joints, and flattening into topological order.
#pragma once

#include <string>
#include <vector>

#include "robodyn/common/error.h"
#include "robodyn/model/mechanism.h"
#include "robodyn/model/mechanism_physics.h"

namespace robodyn {

/// Thrown by build() for a physically invalid inertia; names the offending body so that
/// readers of model files can point at its line.
class InertiaError : public Error {
 public:
  InertiaError(const std::string& message, std::string body) : Error(message), body_(std::move(body)) {}
  const std::string& body() const { return body_; }

 private:
  std::string body_;
};

struct BuildOptions {
  /// Lump each fixed joint's child into its parent (inertia added, the child kept as a
  /// Frame named after it with its geometry). RigidBodyDynamics.jl's default.
  bool merge_fixed_joints = true;
  /// Physics problems (mechanism_physics.h: inadmissible inertias on moving bodies, singular
  /// joints) are errors (InertiaError); false makes them warnings of the Mechanism.
  bool strict_inertia = true;
};

class MechanismBuilder {
 public:
  explicit MechanismBuilder(std::string name = "robot");

  static constexpr BodyId world() { return 0; }
  const std::string& name() const { return name_; }

  /// A body with its spatial inertia expressed in its own frame.
  BodyId add_body(const std::string& name, const SpatialInertia<double>& inertia);
  JointId add_joint(const JointSpec& spec);
  FrameId add_frame(const std::string& name, BodyId body, const Transform<double>& X_BF);
  void add_visual(const Visual& visual);
  void add_collision(const Collision& collision);
  void add_loop_joint(const LoopJoint& joint);
  /// A coupling q_joint = multiplier · q_mimicked + offset between two joints, by name.
  void add_mimic_joint(const MimicJoint& mimic);
  /// A warning carried into the built Mechanism's warnings() (e.g. from the model file).
  void add_warning(std::string warning);
  void set_gravity(const Vec3<double>& g) { gravity_ = g; }

  int num_bodies() const { return static_cast<int>(bodies_.size()); }
  BodyId find_body(const std::string& name) const;

  /// Validates and builds; throws robodyn::Error naming the offending body/joint and values.
  Mechanism build(const BuildOptions& options = {}) const;

 private:
  struct Plan;  // the phases' shared record (mechanism_builder.cc)
  void check_structure(Plan& plan) const;
  void order_tree(Plan& plan) const;
  void merge_fixed(const BuildOptions& options, Plan& plan, Mechanism& m) const;
  Joint flat_joint(const JointSpec& spec, const Plan& plan, int body, Mechanism& m) const;
  void add_joints(const Plan& plan, Mechanism& m) const;
  static void index_coordinates(Mechanism& m);
  void add_frames_and_geometry(const Plan& plan, Mechanism& m) const;

  std::string name_;
  std::vector<Body> bodies_;  // bodies_[0] is the world
  std::vector<JointSpec> joints_;
  std::vector<Frame> frames_;
  std::vector<Visual> visuals_;
  std::vector<Collision> collisions_;
  std::vector<LoopJoint> loop_joints_;
  std::vector<MimicJoint> mimic_joints_;
  std::vector<std::string> warnings_;
  Vec3<double> gravity_{0.0, 0.0, -9.81};
};

}  // namespace robodyn
