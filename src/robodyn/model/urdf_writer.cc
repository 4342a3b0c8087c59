#include "robodyn/model/urdf_writer.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "robodyn/common/error.h"

namespace robodyn {
namespace {

std::string num(double x) {
  std::ostringstream os;
  os.precision(17);
  os << x;
  return os.str();
}

std::string vec(const Vec3<double>& v) { return num(v[0]) + " " + num(v[1]) + " " + num(v[2]); }

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string origin(const Transform<double>& X) {
  return "<origin xyz=\"" + vec(X.p) + "\" rpy=\"" + vec(rotation_to_rpy(X.R)) + "\"/>";
}

std::string geometry(const Geometry& g) {
  if (const auto* b = std::get_if<BoxGeometry>(&g)) return "<box size=\"" + vec(b->size) + "\"/>";
  if (const auto* s = std::get_if<SphereGeometry>(&g)) return "<sphere radius=\"" + num(s->radius) + "\"/>";
  if (const auto* c = std::get_if<CylinderGeometry>(&g))
    return "<cylinder radius=\"" + num(c->radius) + "\" length=\"" + num(c->length) + "\"/>";
  if (const auto* c = std::get_if<CapsuleGeometry>(&g))
    return "<capsule radius=\"" + num(c->radius) + "\" length=\"" + num(c->length) + "\"/>";
  const auto& m = std::get<MeshGeometry>(g);
  // The resolved absolute path keeps the file readable from wherever the URDF is written.
  return "<mesh filename=\"" + escape(m.path.empty() ? m.filename : m.path) + "\" scale=\"" + vec(m.scale) + "\"/>";
}

void write_link(std::ostringstream& os, const Mechanism& m, BodyId b, const std::string& name) {
  os << "  <link name=\"" << escape(name) << "\">\n";
  const SpatialInertia<double>& I = m.body(b).inertia;
  if (b != 0 && I.mass > 0) {
    const Vec3<double> c = I.center_of_mass();
    const Mat3<double> Ic = I.inertia_about_com();
    os << "    <inertial>\n      <origin xyz=\"" << vec(c) << "\" rpy=\"0 0 0\"/>\n      <mass value=\""
       << num(I.mass) << "\"/>\n      <inertia ixx=\"" << num(Ic(0, 0)) << "\" ixy=\"" << num(Ic(0, 1))
       << "\" ixz=\"" << num(Ic(0, 2)) << "\" iyy=\"" << num(Ic(1, 1)) << "\" iyz=\"" << num(Ic(1, 2))
       << "\" izz=\"" << num(Ic(2, 2)) << "\"/>\n    </inertial>\n";
  }
  for (const Visual& v : m.visuals()) {
    if (v.body != b) continue;
    os << "    <visual" << (v.name.empty() ? "" : " name=\"" + escape(v.name) + "\"") << ">\n      "
       << origin(v.X_BG) << "\n      <geometry>" << geometry(v.geometry) << "</geometry>\n"
       << "      <material name=\"" << escape(v.material) << "\"><color rgba=\"" << num(v.rgba[0]) << " "
       << num(v.rgba[1]) << " " << num(v.rgba[2]) << " " << num(v.rgba[3]) << "\"/></material>\n    </visual>\n";
  }
  for (const Collision& c : m.collisions()) {
    if (c.body != b) continue;
    os << "    <collision" << (c.name.empty() ? "" : " name=\"" + escape(c.name) + "\"")
       << (c.group.empty() ? "" : " group=\"" + escape(c.group) + "\"") << ">\n      " << origin(c.X_BG)
       << "\n      <geometry>" << geometry(c.geometry) << "</geometry>\n    </collision>\n";
  }
  os << "  </link>\n";
}

const char* urdf_type(const Joint& j) {
  switch (j.type) {
    case JointType::fixed: return "fixed";
    case JointType::revolute:
      return std::isinf(j.limits.position_lower[0]) && std::isinf(j.limits.position_upper[0]) ? "continuous" : "revolute";
    case JointType::prismatic: return "prismatic";
    case JointType::floating: return "floating";
    case JointType::planar: return "planar";
    case JointType::spherical: break;
  }
  throw Error("joint '" + j.name + "': URDF has no spherical joint type");
}

}  // namespace

std::string mechanism_to_urdf(const Mechanism& m, const UrdfWriteOptions& options) {
  // The world is written as a link only when something other than a single root joint
  // hangs from it (or the user asks for the root joint).
  // The reader recreates a lone floating or fixed root joint named "<root>_to_world" from its
  // options; anything else hanging from the world needs a "world" link to hang from.
  int world_children = 0;
  for (const Joint& j : m.joints()) world_children += j.parent == 0;
  const Joint& first = m.joint(0);
  const bool reader_made_root = world_children == 1 && first.parent == 0 &&
                                (first.type == JointType::floating || first.type == JointType::fixed) &&
                                first.name == m.body(first.child).name + "_to_world" &&
                                first.X_PJ.matrix() == Eigen::Matrix4d::Identity();
  const bool write_world = options.include_root_joint || !reader_made_root;
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n<!-- written by robodyn -->\n<robot name=\"" << escape(m.name()) << "\">\n";
  if (write_world) write_link(os, m, 0, "world");
  for (BodyId b = 1; b < m.num_bodies(); ++b) write_link(os, m, b, m.body(b).name);
  for (const Joint& j : m.joints()) {
    if (!write_world && j.parent == 0) continue;
    os << "  <joint name=\"" << escape(j.name) << "\" type=\"" << urdf_type(j) << "\">\n    <parent link=\""
       << escape(j.parent == 0 ? "world" : m.body(j.parent).name) << "\"/>\n    <child link=\""
       << escape(m.body(j.child).name) << "\"/>\n    " << origin(j.X_PJ) << "\n";
    if (j.type == JointType::revolute || j.type == JointType::prismatic || j.type == JointType::planar)
      os << "    <axis xyz=\"" << vec(j.axis) << "\"/>\n";
    if (j.type == JointType::revolute || j.type == JointType::prismatic) {
      const auto& l = j.limits;
      std::string limit;
      if (!std::isinf(l.position_lower[0])) limit += " lower=\"" + num(l.position_lower[0]) + "\"";
      if (!std::isinf(l.position_upper[0])) limit += " upper=\"" + num(l.position_upper[0]) + "\"";
      if (!std::isinf(l.effort[0])) limit += " effort=\"" + num(l.effort[0]) + "\"";
      if (!std::isinf(l.velocity[0])) limit += " velocity=\"" + num(l.velocity[0]) + "\"";
      if (!limit.empty()) os << "    <limit" << limit << "/>\n";
    }
    if (j.damping != 0 || j.friction != 0)
      os << "    <dynamics damping=\"" << num(j.damping) << "\" friction=\"" << num(j.friction) << "\"/>\n";
    os << "  </joint>\n";
  }
  // Extra frames (merged links included) come back as frames: massless links on fixed joints.
  for (FrameId f = m.num_bodies(); f < static_cast<FrameId>(m.frames().size()); ++f) {
    const Frame& frame = m.frame(f);
    os << "  <link name=\"" << escape(frame.name) << "\"/>\n  <joint name=\"" << escape(frame.name)
       << "_frame\" type=\"fixed\">\n    <parent link=\""
       << escape(frame.body == 0 ? "world" : m.body(frame.body).name) << "\"/>\n    <child link=\""
       << escape(frame.name) << "\"/>\n    " << origin(frame.X_BF) << "\n  </joint>\n";
  }
  for (const LoopJoint& l : m.loop_joints()) {
    os << "  <loop_joint name=\"" << escape(l.name) << "\" type=\""
       << (l.type == JointType::prismatic ? "prismatic" : l.type == JointType::fixed ? "fixed" : "continuous")
       << "\">\n    <axis xyz=\"" << vec(l.axis) << "\"/>\n    <link1 link=\"" << escape(m.body(l.body1).name)
       << "\" xyz=\"" << vec(l.X_1J.p) << "\" rpy=\"" << vec(rotation_to_rpy(l.X_1J.R)) << "\"/>\n    <link2 link=\""
       << escape(m.body(l.body2).name) << "\" xyz=\"" << vec(l.X_2J.p) << "\" rpy=\""
       << vec(rotation_to_rpy(l.X_2J.R)) << "\"/>\n  </loop_joint>\n";
  }
  os << "</robot>\n";
  return os.str();
}

void write_urdf(const Mechanism& m, const std::string& path, const UrdfWriteOptions& options) {
  const std::string text = mechanism_to_urdf(m, options);
  std::ofstream out(path);
  if (!out) throw Error(path + ": cannot open for writing");
  out << text;
  if (!out) throw Error(path + ": write failed");
}

}  // namespace robodyn
