#include "robodyn/model/urdf_mechanism.h"

#include <algorithm>

#include <cmath>
#include <limits>

namespace robodyn {
namespace {

Transform<double> to_transform(const UrdfPose& pose) {
  return Transform<double>(pose.rotation(), pose.xyz);
}

Geometry to_geometry(const UrdfGeometry& g) {
  if (const auto* box = std::get_if<UrdfBox>(&g)) return BoxGeometry{box->size};
  if (const auto* cyl = std::get_if<UrdfCylinder>(&g)) return CylinderGeometry{cyl->radius, cyl->length};
  if (const auto* sph = std::get_if<UrdfSphere>(&g)) return SphereGeometry{sph->radius};
  if (const auto* cap = std::get_if<UrdfCapsule>(&g)) return CapsuleGeometry{cap->radius, cap->length};
  const auto& mesh = std::get<UrdfMesh>(g);
  return MeshGeometry{mesh.filename, mesh.resolved_path, mesh.scale};
}

JointType to_joint_type(UrdfJointType t) {
  switch (t) {
    case UrdfJointType::revolute:
    case UrdfJointType::continuous: return JointType::revolute;
    case UrdfJointType::prismatic: return JointType::prismatic;
    case UrdfJointType::fixed: return JointType::fixed;
    case UrdfJointType::floating: return JointType::floating;
    case UrdfJointType::planar: return JointType::planar;
  }
  return JointType::fixed;
}

JointLimits to_limits(const UrdfJoint& j) {
  JointLimits l;
  if (j.type != UrdfJointType::revolute && j.type != UrdfJointType::prismatic) return l;
  constexpr double inf = std::numeric_limits<double>::infinity();
  l.position_lower = {j.limits.lower.value_or(-inf)};
  l.position_upper = {j.limits.upper.value_or(inf)};
  l.velocity = {j.limits.velocity.value_or(inf)};
  l.effort = {j.limits.effort.value_or(inf)};
  return l;
}

// <mimic> couplings whose mimicked joint exists (the parser warns about the others).
void add_mimic_joints(const UrdfDocument& doc, MechanismBuilder& builder) {
  for (const UrdfJoint& j : doc.joints) {
    if (!j.mimic) continue;
    const bool known = std::any_of(doc.joints.begin(), doc.joints.end(),
                                   [&](const UrdfJoint& other) { return other.name == j.mimic->joint; });
    if (known) builder.add_mimic_joint(MimicJoint{j.name, j.mimic->joint, j.mimic->multiplier, j.mimic->offset});
  }
}

}  // namespace

Mechanism mechanism_from_urdf_document(const UrdfDocument& doc, const UrdfMechanismOptions& options) {
  if (options.strict && !doc.physics_warnings.empty()) {
    const UrdfDocument::PhysicsWarning& first = doc.physics_warnings.front();
    throw UrdfError(first.message + " (an error with strict)", doc.source, first.line);
  }
  MechanismBuilder builder(doc.robot_name);
  for (const std::string& warning : doc.warnings) builder.add_warning(warning);
  // Bodies in topological order so that body ids follow the tree.
  std::vector<BodyId> body_of_link(doc.links.size(), -1);
  // A root link named "world" is the world itself (the usual way to write a fixed-base
  // URDF, and what write_urdf produces when joints hang from the world).
  const bool root_is_world = doc.root_link_name == "world";
  if (root_is_world && options.floating)
    throw UrdfError(doc.source + ": the root link is 'world'; it cannot get a floating base", doc.source, 0);
  for (std::size_t li : doc.topological_order) {
    const UrdfLink& link = doc.links[li];
    if (root_is_world && li == doc.root_link) {
      body_of_link[li] = MechanismBuilder::world();
      continue;
    }
    SpatialInertia<double> inertia;
    if (link.inertial) {
      const Mat3<double> R = link.inertial->origin.rotation();
      inertia = SpatialInertia<double>::from_com(link.inertial->mass, link.inertial->origin.xyz,
                                                 R * link.inertial->inertia_about_com() * R.transpose());
    }
    body_of_link[li] = builder.add_body(link.name, inertia);
  }
  JointSpec root;
  root.name = doc.root_link_name + "_to_world";
  root.type = options.floating ? JointType::floating : JointType::fixed;
  root.parent = MechanismBuilder::world();
  root.child = body_of_link[doc.root_link];
  if (!root_is_world) builder.add_joint(root);
  for (std::size_t li : doc.topological_order) {
    if (!doc.parent_joint[li]) continue;
    const UrdfJoint& uj = doc.joints[*doc.parent_joint[li]];
    JointSpec spec;
    spec.name = uj.name;
    spec.type = to_joint_type(uj.type);
    spec.parent = body_of_link[uj.parent_link];
    spec.child = body_of_link[uj.child_link];
    spec.X_PJ = to_transform(uj.origin);
    spec.axis = uj.axis;
    spec.limits = to_limits(uj);
    spec.damping = uj.dynamics.damping;
    spec.friction = uj.dynamics.friction;
    builder.add_joint(spec);
  }
  add_mimic_joints(doc, builder);
  for (std::size_t li = 0; li < doc.links.size(); ++li) {
    const UrdfLink& link = doc.links[li];
    for (const UrdfVisual& v : link.visuals) {
      Visual vis;
      vis.name = v.name;
      vis.body = body_of_link[li];
      vis.X_BG = to_transform(v.origin);
      vis.geometry = to_geometry(v.geometry);
      vis.material = v.material_name;
      if (v.rgba) vis.rgba = {(*v.rgba)[0], (*v.rgba)[1], (*v.rgba)[2], (*v.rgba)[3]};
      builder.add_visual(vis);
    }
    for (const UrdfCollision& c : link.collisions) {
      Collision col;
      col.name = c.name;
      col.body = body_of_link[li];
      col.X_BG = to_transform(c.origin);
      col.geometry = to_geometry(c.geometry);
      col.group = c.group;
      builder.add_collision(col);
    }
  }
  for (const UrdfLoopJoint& l : doc.loop_joints) {
    LoopJoint lj;
    lj.name = l.name;
    lj.type = to_joint_type(l.type);
    lj.body1 = body_of_link[l.link1_index];
    lj.body2 = body_of_link[l.link2_index];
    lj.X_1J = to_transform(l.link1_pose);
    lj.X_2J = to_transform(l.link2_pose);
    lj.axis = l.axis;
    builder.add_loop_joint(lj);
  }
  BuildOptions build;
  build.merge_fixed_joints = options.merge_fixed_joints;
  build.strict_inertia = options.strict;
  try {
    return builder.build(build);
  } catch (const InertiaError& e) {
    // Point at the <inertial> of the offending link (or of the first link merged into it:
    // the body keeps the name of its own link).
    int line = 0;
    for (const UrdfLink& link : doc.links)
      if (link.name == e.body()) line = link.inertial ? link.inertial->line : link.line;
    throw UrdfError(doc.source + ":" + std::to_string(line) + ": <link name=\"" + e.body() +
                        "\">: " + e.what(),
                    doc.source, line);
  } catch (const Error& e) {
    throw UrdfError(doc.source + ": " + e.what(), doc.source, 0);
  }
}

Mechanism mechanism_from_urdf(const std::string& path, const UrdfMechanismOptions& options) {
  return mechanism_from_urdf_document(parse_urdf_file(path, options.parse), options);
}

}  // namespace robodyn
