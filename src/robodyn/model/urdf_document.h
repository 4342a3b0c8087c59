// A URDF file read into plain, validated data: what the file says, with every name resolved
// and the link graph checked to be a tree (plus Drake <loop_joint> closures).
//
// This is the parsing layer only. Turning a document into a `Mechanism` (merging fixed
// joints, adding a floating base, checking that every moving body has a physically valid
// inertia) happens later, in the Mechanism builder. What a document already guarantees:
//   - the XML was well formed, the root element is <robot name="…">;
//   - link names are unique and non-empty; joint and loop-joint names are unique (together)
//     and non-empty;
//   - every joint names existing parent and child links, no link has two parent joints, the
//     joints form one tree with a single root link (no cycles);
//   - every number is finite; masses are ≥ 0; sizes and radii are ≥ 0; axes of joints that
//     use them are non-zero and stored normalized; lower ≤ upper for joint limits.
// What urdfdom accepts but these guarantees exclude is not an error: the element is read with
// urdfdom's defaults or ignored, with a located warning (docs/models.md#leniency).
//
// Frames (URDF conventions, docs/design.md#conventions): every link L has a frame; a joint J with parent link P
// and child link C has a frame J whose pose in P is the joint's `origin`; at the joint's zero
// configuration the child's frame C coincides with J. Poses are (xyz, rpy) with
// R = Rz(yaw) Ry(pitch) Rx(roll). Units are SI: metres, radians, kilograms, newtons, seconds.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <Eigen/Core>

namespace robodyn {

/// A URDF `<origin xyz="…" rpy="…"/>`: the pose of a child frame F in a parent frame P.
struct UrdfPose {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();  ///< p_PF_P: origin of F in P, metres
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  ///< roll, pitch, yaw about P's fixed x, y, z (rad)

  /// R_PF = Rz(yaw) Ry(pitch) Rx(roll): columns are F's axes expressed in P.
  Eigen::Matrix3d rotation() const;
};

/// R = Rz(rpy[2]) Ry(rpy[1]) Rx(rpy[0]) (URDF fixed-axis roll-pitch-yaw, docs/design.md#conventions).
Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy);

/// A link's `<inertial>`: mass and rotational inertia about the centre of mass.
struct UrdfInertial {
  UrdfPose origin;    ///< pose of the inertial frame I in the link frame L; I's origin is the CoM
  double mass = 0.0;  ///< kg, ≥ 0 (validity of the whole inertia is checked by the builder)
  // Inertia tensor about the CoM, expressed in the inertial frame I (kg m²). All finite.
  double ixx = 0.0, ixy = 0.0, ixz = 0.0, iyy = 0.0, iyz = 0.0, izz = 0.0;
  int line = 0;  ///< line of the <inertial> element

  /// The symmetric 3×3 inertia about the CoM in frame I: [ixx ixy ixz; ixy iyy iyz; ixz iyz izz].
  Eigen::Matrix3d inertia_about_com() const;
};

/// `<box size="x y z"/>`: centred on the geometry frame's origin, edges along its axes.
struct UrdfBox {
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< full side lengths along x, y, z (m), ≥ 0
};

/// `<cylinder radius length/>`: centred on the geometry frame's origin, axis along its z.
struct UrdfCylinder {
  double radius = 0.0;  ///< m, ≥ 0
  double length = 0.0;  ///< m, ≥ 0, total length along z
};

/// `<sphere radius/>`: centred on the geometry frame's origin.
struct UrdfSphere {
  double radius = 0.0;  ///< m, ≥ 0 (radius 0 is a contact point, as in Atlas's feet)
};

/// `<mesh filename scale/>`: a mesh file whose coordinates are in the geometry frame.
struct UrdfMesh {
  std::string filename;       ///< as written in the file (package://…, file://…, relative, absolute)
  std::string resolved_path;  ///< absolute path of an existing file, or empty if not found (warned)
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();  ///< per-axis scale applied to the mesh vertices
};

/// `<capsule radius length/>` (not in the URDF specification, but written by many tools and
/// read by Drake and Pinocchio): a cylinder of `length` along z with hemispherical caps.
struct UrdfCapsule {
  double radius = 0.0;  ///< m, ≥ 0
  double length = 0.0;  ///< m, ≥ 0, length of the cylindrical part (caps excluded)
};

/// One of the four URDF shapes, or a capsule.
using UrdfGeometry = std::variant<UrdfBox, UrdfCylinder, UrdfSphere, UrdfMesh, UrdfCapsule>;

/// A robot-level `<material name><color rgba/><texture filename/></material>` definition, or one
/// defined inline in a visual (inline definitions with a colour become visible to later visuals
/// by name, as in urdfdom).
struct UrdfMaterial {
  std::string name;
  std::optional<Eigen::Vector4d> rgba;  ///< red, green, blue, alpha, each in [0, 1]
  std::string texture_filename;         ///< as written, empty if none
  int line = 0;
};

/// A link's `<visual>`: geometry to draw, rigidly attached to the link.
struct UrdfVisual {
  std::string name;  ///< optional name attribute, empty if absent
  UrdfPose origin;   ///< pose of the geometry frame G in the link frame L
  UrdfGeometry geometry;
  std::string material_name;            ///< the <material name="…">, empty if none
  std::optional<Eigen::Vector4d> rgba;  ///< the colour: inline <color>, else the named definition
  std::string texture_filename;         ///< inline <texture>, else the named definition's, as written
  std::string group;                    ///< the `group` attribute (Drake collision groups), or empty
  int line = 0;
};

/// A link's `<collision>`: geometry for contact, rigidly attached to the link.
struct UrdfCollision {
  std::string name;  ///< optional name attribute, empty if absent
  UrdfPose origin;   ///< pose of the geometry frame G in the link frame L
  UrdfGeometry geometry;
  std::string group;  ///< the `group` attribute (Atlas's "heel", "toe", …), or empty
  int line = 0;
};

/// A `<link>`.
struct UrdfLink {
  std::string name;
  int line = 0;
  std::optional<UrdfInertial> inertial;  ///< absent: a massless frame (sensor frames, tool points)
  std::vector<UrdfVisual> visuals;
  std::vector<UrdfCollision> collisions;
};

/// The six URDF joint types.
enum class UrdfJointType { revolute, continuous, prismatic, fixed, floating, planar };

/// "revolute", "continuous", … (the URDF spelling).
std::string_view to_string(UrdfJointType type);

/// `<limit lower upper effort velocity/>`; each value is absent if the file does not give it.
/// Units: rad, rad/s, N m for rotational joints; m, m/s, N for prismatic ones.
struct UrdfJointLimits {
  std::optional<double> lower;     ///< lowest position; lower ≤ upper when both are given
  std::optional<double> upper;     ///< highest position
  std::optional<double> effort;    ///< largest |torque| or |force|
  std::optional<double> velocity;  ///< largest |velocity|
};

/// `<dynamics damping friction/>`; zero when absent.
struct UrdfJointDynamics {
  double damping = 0.0;   ///< viscous: N m s/rad (rotational) or N s/m (prismatic)
  double friction = 0.0;  ///< Coulomb: N m (rotational) or N (prismatic)
};

/// `<mimic joint multiplier offset/>`: q = multiplier · q_joint + offset. Kept, not enforced.
struct UrdfMimic {
  std::string joint;  ///< the name of the mimicked joint (not checked to exist; a warning if not)
  double multiplier = 1.0;
  double offset = 0.0;
};

/// A tree `<joint>` from link `parent` to link `child`.
struct UrdfJoint {
  std::string name;
  int line = 0;
  UrdfJointType type = UrdfJointType::fixed;
  std::string parent;          ///< parent link name
  std::string child;           ///< child link name
  std::size_t parent_link = 0;  ///< index of the parent in UrdfDocument::links
  std::size_t child_link = 0;   ///< index of the child in UrdfDocument::links
  UrdfPose origin;              ///< pose of the joint frame J in the parent link frame P
  /// Unit axis in the joint frame J: rotation axis (revolute, continuous), translation direction
  /// (prismatic), plane normal (planar). Default (1, 0, 0). Unused by fixed and floating joints.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  UrdfJointLimits limits;
  UrdfJointDynamics dynamics;
  std::optional<UrdfMimic> mimic;
};

/// A Drake `<loop_joint name type><axis/><link1 link rpy xyz/><link2 link rpy xyz/></loop_joint>`:
/// a joint closing a kinematic loop between two links of the tree. Its joint frame is fixed in
/// link1 at `link1_pose`; at zero configuration link2's frame `link2_pose` coincides with it.
struct UrdfLoopJoint {
  std::string name;
  int line = 0;
  UrdfJointType type = UrdfJointType::continuous;  ///< revolute, continuous, prismatic or fixed
  std::string link1;             ///< name of the first link
  std::string link2;             ///< name of the second link
  std::size_t link1_index = 0;   ///< index of link1 in UrdfDocument::links
  std::size_t link2_index = 0;   ///< index of link2 in UrdfDocument::links
  UrdfPose link1_pose;           ///< pose of the loop joint's frame in link1's frame
  UrdfPose link2_pose;           ///< pose of the loop joint's frame in link2's frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< unit axis in the joint frame
};

/// A whole URDF file. Links and joints are in document order.
struct UrdfDocument {
  std::string robot_name;   ///< <robot name="…">
  std::string source;       ///< the file path as given, or the source name of a parsed string
  std::vector<UrdfLink> links;
  std::vector<UrdfJoint> joints;
  std::vector<UrdfLoopJoint> loop_joints;
  std::vector<UrdfMaterial> materials;  ///< robot-level <material> definitions, document order

  std::size_t root_link = 0;   ///< index in `links` of the one link without a parent joint
  std::string root_link_name;  ///< links[root_link].name
  /// Every link index once, each parent before its children (depth-first preorder from the
  /// root, children in document order of their joints, so every subtree is contiguous).
  std::vector<std::size_t> topological_order;
  /// For each link index: the index in `joints` of the joint whose child it is; none for the root.
  std::vector<std::optional<std::size_t>> parent_joint;

  /// Everything read but not used, or suspicious: "FILE:LINE: <element …>: what; …", one line
  /// each. Unsupported elements (<gazebo>, <transmission>, …) are reported once per element
  /// name with the first line and the number of occurrences.
  std::vector<std::string> warnings;

  /// The warnings about physical meaning that urdfdom accepts silently (defaulted or ignored
  /// inertias, lower > upper limits, negative damping, zero axes): also in `warnings`; the
  /// Mechanism layer turns them into errors in strict mode (UrdfMechanismOptions::strict).
  struct PhysicsWarning {
    std::string message;  ///< "FILE:LINE: <element>: what; what was done instead"
    int line = 0;
  };
  std::vector<PhysicsWarning> physics_warnings;

  /// The index of the link with this name, or none.
  std::optional<std::size_t> find_link(std::string_view name) const;
  /// The index of the (tree) joint with this name, or none.
  std::optional<std::size_t> find_joint(std::string_view name) const;
};

}  // namespace robodyn
