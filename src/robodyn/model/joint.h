// Joint types and the per-joint data of a Mechanism. Every joint connects a parent body to
// a child body; the child's body frame is the joint frame after the motion, so
// X_parent_child(q) = X_PJ · X_J(q).
//
// Coordinates of each type (q: positions, v: velocities; every v is the twist of the child
// w.r.t. the parent expressed in the CHILD frame, and the motion subspace S is constant in
// the child frame):
//   fixed      nq 0 nv 0
//   revolute   nq 1 nv 1  q = angle about `axis`; S = [axis; 0]
//   prismatic  nq 1 nv 1  q = offset along `axis`; S = [0; axis]
//   floating   nq 7 nv 6  q = [qw qx qy qz x y z] (unit quaternion, position of the child
//                         origin in the parent); v = [ω; v] (child frame); S = I₆
//   planar     nq 3 nv 3  q = [x y θ]: translation x·e_x + y·e_y then rotation θ about the
//                         normal n = `axis` (e_x × e_y = n); v = [v_x v_y ω] with v_x, v_y
//                         along the child's e_x, e_y; S = [0 0 n; e_x e_y 0]
//   spherical  nq 4 nv 3  q = [qw qx qy qz]; v = ω (child frame); S = [I₃; 0]
// Bias acceleration: S is constant in the child frame for every type, so a joint's own bias
// acceleration Ṡ v is zero there; in world coordinates it is V_WB ×ₘ (S_W v) (dynamics).
// Coordinate names (`robodyn info`): one-coordinate joints use the joint's name; others add a
// suffix: floating J_qw J_qx J_qy J_qz J_x J_y J_z / J_wx J_wy J_wz J_vx J_vy J_vz; planar
// J_x J_y J_theta / J_vx J_vy J_w; spherical J_qw J_qx J_qy J_qz / J_wx J_wy J_wz.
#pragma once

#include <string>
#include <vector>

#include "robodyn/spatial/spatial.h"

namespace robodyn {

using BodyId = int;   ///< index into Mechanism::bodies(); 0 is the world
using JointId = int;  ///< index into Mechanism::joints()

/// In a built Mechanism, tree joint j moves body j + 1: bodies are numbered from the world in
/// depth-first order and each non-world body has exactly one parent joint, numbered alike.
constexpr BodyId child_body(JointId j) { return j + 1; }
/// The tree joint that moves body b (b > 0) of a built Mechanism.
constexpr JointId parent_joint(BodyId b) { return b - 1; }
using FrameId = int;  ///< index into Mechanism::frames()

enum class JointType { fixed, revolute, prismatic, floating, planar, spherical };

const char* joint_type_name(JointType type);
int joint_nq(JointType type);
int joint_nv(JointType type);

/// Limits per coordinate; ±infinity where the URDF gives none.
struct JointLimits {
  std::vector<double> position_lower, position_upper;  ///< per q [rad or m]
  std::vector<double> velocity, effort;                ///< per v, symmetric bounds [rad/s, N m]
};

/// What a user gives the builder.
struct JointSpec {
  std::string name;
  JointType type = JointType::revolute;
  BodyId parent = 0;
  BodyId child = 0;
  Transform<double> X_PJ;                    ///< joint frame in the parent body frame
  Vec3<double> axis = Vec3<double>::UnitX();  ///< revolute/prismatic axis, planar normal
  JointLimits limits;                         ///< empty vectors = unlimited
  double damping = 0.0;                       ///< viscous [N m s/rad], kept, not applied
  double friction = 0.0;                      ///< Coulomb [N m], kept, not applied
};

/// A joint of a built Mechanism.
struct Joint {
  std::string name;
  JointType type = JointType::fixed;
  BodyId parent = 0;                 ///< parent body
  BodyId child = 0;                  ///< child body (== joint id + 1 in a built Mechanism)
  Transform<double> X_PJ;            ///< joint frame before motion, in the parent body frame
  Vec3<double> axis = Vec3<double>::UnitX();  ///< unit axis (revolute, prismatic) or normal (planar)
  Vec3<double> planar_x = Vec3<double>::UnitX(), planar_y = Vec3<double>::UnitY();
  int nq = 0, nv = 0;
  int q_index = 0, v_index = 0;      ///< first coordinate in q and in v
  Mat6<double> S = Mat6<double>::Zero();  ///< motion subspace in the child frame (first nv columns)
  JointLimits limits;                ///< sized nq / nv, ±inf where unlimited
  double damping = 0.0, friction = 0.0;
};

/// A joint closing a kinematic loop between two bodies already in the tree (Drake's
/// <loop_joint>); the constraint it imposes is handled by the constrained dynamics.
struct LoopJoint {
  std::string name;
  JointType type = JointType::revolute;
  BodyId body1 = 0, body2 = 0;
  Transform<double> X_1J;  ///< joint frame in body1's frame
  Transform<double> X_2J;  ///< joint frame in body2's frame
  Vec3<double> axis = Vec3<double>::UnitX();
};

/// A URDF <mimic>: `joint`'s coordinate follows `mimicked`'s, q = multiplier · q_mimicked + offset
/// (so v = multiplier · v_mimicked), for one-coordinate joints. The mimicking joint keeps its
/// coordinate; the relation is a holonomic coupling constraint, enforced with the loop
/// constraints (dynamics/loop_constraints.h; docs/editing.md#mimic-joints says why).
struct MimicJoint {
  std::string joint;     ///< the mimicking joint
  std::string mimicked;  ///< the joint it follows
  double multiplier = 1.0;
  double offset = 0.0;   ///< [rad or m]
  JointId joint_id = -1, mimicked_id = -1;  ///< set in a built Mechanism
};

}  // namespace robodyn
