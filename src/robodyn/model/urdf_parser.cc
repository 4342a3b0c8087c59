// URDF text → UrdfDocument: reads every element robodyn uses, checks names, numbers and the
// link tree, resolves mesh files and materials, and lists everything else as warnings.
#include "robodyn/model/urdf_parser.h"

#include "robodyn/common/bounded_file.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "robodyn/model/package_path.h"
#include "robodyn/model/urdf_link_tree.h"
#include "robodyn/model/urdf_xml_reader.h"

namespace robodyn {
namespace {

namespace fs = std::filesystem;
using urdf_detail::describe;
using urdf_detail::optional_attribute;
using urdf_detail::optional_number;
using urdf_detail::quote_text;
using urdf_detail::required_attribute;
using urdf_detail::required_child;
using urdf_detail::required_number;
using urdf_detail::required_vector3;
using urdf_detail::required_vector4;
using urdf_detail::SourceContext;
using urdf_detail::tag_name;
using urdf_detail::printable;
using urdf_detail::unique_child;
using urdf_detail::vector3_or;
using urdf_detail::XMLElement;

bool named(const XMLElement* element, const char* name) { return std::strcmp(element->Name(), name) == 0; }

std::optional<UrdfJointType> joint_type_from_string(std::string_view text) {
  for (UrdfJointType type : {UrdfJointType::revolute, UrdfJointType::continuous, UrdfJointType::prismatic,
                             UrdfJointType::fixed, UrdfJointType::floating, UrdfJointType::planar}) {
    if (to_string(type) == text) return type;
  }
  return std::nullopt;
}

constexpr std::string_view kShapes = "<box>, <cylinder>, <sphere>, <mesh>, <capsule>";

bool uses_axis(UrdfJointType type) {
  return type != UrdfJointType::fixed && type != UrdfJointType::floating;
}

class UrdfReader {
 public:
  UrdfReader(std::string source, const UrdfParseOptions& options, fs::path base_dir)
      : context_(std::move(source)),
        base_dir_(std::move(base_dir)),
        packages_(urdf_package_search_dirs(
            std::vector<fs::path>(options.package_dirs.begin(), options.package_dirs.end()),
            options.use_package_path_environment ? package_path_from_environment() : std::vector<fs::path>{},
            base_dir_)) {}

  UrdfDocument read(std::string_view xml) {
    if (const std::size_t nul = xml.find('\0'); nul != std::string_view::npos) {
      const auto line = 1 + std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(nul), '\n');
      context_.fail_at_line(static_cast<int>(line), "malformed XML: a NUL byte at offset " + std::to_string(nul) +
                                                        "; expected text");
    }
    tinyxml2::XMLDocument xml_document;
    if (xml_document.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
      context_.fail_at_line(xml_document.ErrorLineNum(),
                            "malformed XML: " + tinyxml_error(xml_document) + "; expected well-formed XML");
    }
    const XMLElement* robot = xml_document.RootElement();
    if (robot == nullptr) context_.fail_at_line(0, "no root element; expected <robot name=\"…\">");
    if (!named(robot, "robot")) context_.fail(robot, "root element is <" + tag_name(robot) + ">; expected <robot>");
    if (const XMLElement* second = robot->NextSiblingElement()) {
      context_.fail(second, "a second top-level element after <robot>; expected only one <robot>");
    }
    return read_robot(robot);
  }

 private:
  static std::string tinyxml_error(const tinyxml2::XMLDocument& xml_document) {
    // ErrorStr() is "Error=NAME ErrorID=N (0x..) Line number=L[: detail]"; keep NAME and detail.
    // The detail may quote raw input (newlines, megabytes): keep it printable and short.
    std::string text = xml_document.ErrorName();
    const std::string full = xml_document.ErrorStr();
    if (const std::size_t colon = full.find(": "); colon != std::string::npos) {
      text += ": " + printable(std::string_view(full).substr(colon + 2), 120);
    }
    return text;
  }

  UrdfDocument read_robot(const XMLElement* robot) {
    UrdfDocument document;
    document.source = context_.source();
    document.robot_name = required_attribute(context_, robot, "name", /*allow_empty=*/true);
    if (document.robot_name.empty()) context_.warn(robot, "empty robot name (urdfdom accepts it); the model is unnamed");
    for (const XMLElement* e = robot->FirstChildElement("material"); e; e = e->NextSiblingElement("material")) {
      read_robot_material(e);
    }
    std::unordered_map<std::string, int> link_lines, joint_lines;
    auto check_unique = [&](std::unordered_map<std::string, int>& lines, const XMLElement* e,
                            const std::string& name, const char* what) {
      auto [it, inserted] = lines.emplace(name, e->GetLineNum());
      if (!inserted) {
        context_.fail(e, std::string("duplicate ") + what + " name " + quote_text(name) + " (first on line " +
                             std::to_string(it->second) + "); expected unique " + what + " names");
      }
    };
    for (const XMLElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
      if (named(e, "link")) {
        document.links.push_back(read_link(e));
        check_unique(link_lines, e, document.links.back().name, "link");
      } else if (named(e, "joint")) {
        document.joints.push_back(read_joint(e));
        check_unique(joint_lines, e, document.joints.back().name, "joint");
      } else if (named(e, "loop_joint")) {
        document.loop_joints.push_back(read_loop_joint(e));
        check_unique(joint_lines, e, document.loop_joints.back().name, "joint");
      } else if (!named(e, "material")) {
        context_.note_unsupported(e);
      }
    }
    if (document.links.empty()) context_.fail(robot, "no <link>; expected at least one link");
    urdf_detail::connect_link_tree(document, context_);
    for (const UrdfJoint& joint : document.joints) {
      if (joint.mimic && joint_lines.count(joint.mimic->joint) == 0) {
        warnings_at_line_.push_back(context_.source() + ":" + std::to_string(joint.line) + ": <joint name=" +
                                    quote_text(joint.name) + ">: mimics unknown joint " + quote_text(joint.mimic->joint) +
                                    "; the mimic is kept but names no joint");
      }
    }
    document.materials = std::move(robot_materials_);
    document.warnings = context_.warnings();
    document.physics_warnings = context_.physics_warnings();
    document.warnings.insert(document.warnings.end(), warnings_at_line_.begin(), warnings_at_line_.end());
    return document;
  }

  // ---- materials ----

  UrdfMaterial read_material_definition(const XMLElement* e) {
    UrdfMaterial material;
    material.name = required_attribute(context_, e, "name", /*allow_empty=*/true);
    material.line = e->GetLineNum();
    for (const XMLElement* child = e->FirstChildElement(); child; child = child->NextSiblingElement()) {
      if (named(child, "color")) {
        if (material.rgba) {
          context_.warn(child, "a second <color>; the first is used");
          continue;
        }
        ignore_on_error("the colour is ignored", [&] { material.rgba = read_rgba(child); });
      } else if (named(child, "texture")) {
        material.texture_filename = optional_attribute(child, "filename").value_or("");
        if (material.texture_filename.empty()) context_.warn(child, "<texture> without a filename; ignored");
      } else {
        context_.note_unsupported(child);
      }
    }
    return material;
  }

  Eigen::Vector4d read_rgba(const XMLElement* color) const {
    const Eigen::Vector4d rgba = required_vector4(context_, color, "rgba");
    for (int i = 0; i < 4; ++i) {
      if (rgba[i] < 0.0 || rgba[i] > 1.0) {
        context_.fail(color, "attribute rgba has component " + std::to_string(rgba[i]) +
                                 "; expected 4 numbers in [0, 1]");
      }
    }
    return rgba;
  }

  // Runs `read`; a UrdfError from it becomes a warning that `what` is ignored. This is how
  // robodyn reads what urdfdom reads: urdfdom drops a malformed <visual>, <collision>,
  // <inertial> or colour with a message and keeps the rest of the model.
  template <typename Read>
  void ignore_on_error(std::string_view what, Read&& read, bool physics = false) {
    try {
      read();
    } catch (const UrdfError& error) {
      std::string message = std::string(error.what()) + " (" + std::string(what) + ", as urdfdom does)";
      if (physics) context_.warn_physics_message(std::move(message), error.line());
      else context_.warn_message(std::move(message));
    }
  }

  void read_robot_material(const XMLElement* e) {
    UrdfMaterial material = read_material_definition(e);
    auto [it, inserted] = material_index_.emplace(material.name, robot_materials_.size());
    if (!inserted) {
      context_.warn(e, "material " + quote_text(material.name) + " defined again (first on line " +
                           std::to_string(robot_materials_[it->second].line) + "); the first definition is used");
      return;
    }
    robot_materials_.push_back(std::move(material));
  }

  const UrdfMaterial* find_material(const std::string& name) const {
    if (auto it = material_index_.find(name); it != material_index_.end()) return &robot_materials_[it->second];
    if (auto it = inline_materials_.find(name); it != inline_materials_.end()) return &it->second;
    return nullptr;
  }

  // ---- poses and geometry ----

  UrdfPose read_pose(const XMLElement* e) const {
    UrdfPose pose;
    if (e == nullptr) return pose;
    pose.xyz = vector3_or(context_, e, "xyz", Eigen::Vector3d::Zero());
    pose.rpy = vector3_or(context_, e, "rpy", Eigen::Vector3d::Zero());
    return pose;
  }

  // An optional coefficient that must be ≥ 0: absent is 0; negative is 0 with a physics
  // warning (urdfdom keeps it, but negative damping or friction would add energy).
  double non_negative_or_zero(const XMLElement* e, const char* name) {
    const double value = optional_number(context_, e, name).value_or(0.0);
    if (value >= 0.0) return value;
    context_.warn_physics(e, std::string("negative ") + name + " " + quote_text(e->Attribute(name)) + "; 0 is used");
    return 0.0;
  }

  double non_negative(const XMLElement* e, const char* name, const char* unit) const {
    const double value = required_number(context_, e, name);
    if (value < 0.0) {
      context_.fail(e, std::string("negative ") + name + " " + quote_text(e->Attribute(name)) + "; expected " + name +
                           " ≥ 0 " + unit);
    }
    return value;
  }

  UrdfGeometry read_geometry(const XMLElement* geometry) {
    const XMLElement* shape = geometry->FirstChildElement();
    if (shape == nullptr) {
      context_.fail(geometry, "empty <geometry>; expected one of " + std::string(kShapes));
    }
    if (const XMLElement* second = shape->NextSiblingElement()) {
      context_.warn(second, "a second shape in <geometry> (<" + tag_name(shape) + "> on line " +
                                std::to_string(shape->GetLineNum()) + "); only the first is used");
    }
    if (named(shape, "box")) {
      UrdfBox box{required_vector3(context_, shape, "size")};
      if ((box.size.array() < 0.0).any()) {
        context_.fail(shape, "negative size " + quote_text(shape->Attribute("size")) + "; expected sizes ≥ 0 m");
      }
      return box;
    }
    if (named(shape, "cylinder")) {
      return UrdfCylinder{non_negative(shape, "radius", "m"), non_negative(shape, "length", "m")};
    }
    if (named(shape, "sphere")) return UrdfSphere{non_negative(shape, "radius", "m")};
    if (named(shape, "capsule")) {
      return UrdfCapsule{non_negative(shape, "radius", "m"), non_negative(shape, "length", "m")};
    }
    if (named(shape, "mesh")) {
      UrdfMesh mesh;
      mesh.filename = required_attribute(context_, shape, "filename");
      mesh.scale = vector3_or(context_, shape, "scale", Eigen::Vector3d::Ones());
      if (auto path = resolve_urdf_filename(mesh.filename, base_dir_, packages_)) {
        mesh.resolved_path = path->string();
      } else {
        context_.warn(shape, "mesh file " + quote_text(mesh.filename) +
                                 " not found (package://NAME/ is searched in --package-path directories, then "
                                 "ROBODYN_PACKAGE_PATH, then the URDF's folder and its ancestors; other names are "
                                 "relative to the URDF's folder); the geometry is kept without a file");
      }
      return mesh;
    }
    context_.fail(shape, "unknown geometry <" + tag_name(shape) + ">; expected one of " + std::string(kShapes));
  }

  // ---- links ----

  // A missing <inertia> or missing components are zero (a point mass, or a tensor with those
  // entries 0) with a physics warning; anything else wrong throws (and the caller ignores the
  // whole <inertial>, as urdfdom does).
  UrdfInertial read_inertial(const XMLElement* e) {
    UrdfInertial inertial;
    inertial.line = e->GetLineNum();
    inertial.origin = read_pose(unique_child(context_, e, "origin"));
    const XMLElement* mass = required_child(context_, e, "mass");
    inertial.mass = required_number(context_, mass, "value");
    if (inertial.mass < 0.0) {
      context_.fail(mass, "negative mass " + quote_text(mass->Attribute("value")) + "; expected mass ≥ 0 kg");
    }
    const XMLElement* inertia = unique_child(context_, e, "inertia");
    if (inertia == nullptr) {
      context_.warn_physics(e, "no <inertia>; the rotational inertia about the centre of mass is taken as zero");
      return inertial;
    }
    std::string missing;
    auto component = [&](const char* name) {
      const std::optional<double> value = optional_number(context_, inertia, name);
      if (!value) missing += (missing.empty() ? "" : ", ") + std::string(name);
      return value.value_or(0.0);
    };
    inertial.ixx = component("ixx");
    inertial.ixy = component("ixy");
    inertial.ixz = component("ixz");
    inertial.iyy = component("iyy");
    inertial.iyz = component("iyz");
    inertial.izz = component("izz");
    if (!missing.empty()) context_.warn_physics(inertia, "missing attributes " + missing + "; taken as 0");
    return inertial;
  }

  void note_unknown_children(const XMLElement* e, std::initializer_list<const char*> known) {
    for (const XMLElement* child = e->FirstChildElement(); child; child = child->NextSiblingElement()) {
      bool is_known = false;
      for (const char* name : known) is_known = is_known || named(child, name);
      if (!is_known) context_.note_unsupported(child);
    }
  }

  UrdfVisual read_visual(const XMLElement* e) {
    UrdfVisual visual;
    visual.line = e->GetLineNum();
    visual.name = optional_attribute(e, "name").value_or("");
    visual.group = optional_attribute(e, "group").value_or("");
    visual.origin = read_pose(unique_child(context_, e, "origin"));
    visual.geometry = read_geometry(required_child(context_, e, "geometry"));
    if (const XMLElement* material_element = unique_child(context_, e, "material")) {
      UrdfMaterial material = read_material_definition(material_element);
      visual.material_name = material.name;
      if (material.rgba || !material.texture_filename.empty()) {
        visual.rgba = material.rgba;
        visual.texture_filename = material.texture_filename;
        if (!material.name.empty() && find_material(material.name) == nullptr) {
          inline_materials_.emplace(material.name, material);
        }
      } else if (const UrdfMaterial* defined = find_material(material.name)) {
        visual.rgba = defined->rgba;
        visual.texture_filename = defined->texture_filename;
      } else {
        context_.warn(material_element, "material " + quote_text(material.name) +
                                            " has no <color> or <texture> and is not defined elsewhere; the visual "
                                            "has no colour");
      }
    }
    note_unknown_children(e, {"origin", "geometry", "material"});
    return visual;
  }

  UrdfCollision read_collision(const XMLElement* e) {
    UrdfCollision collision;
    collision.line = e->GetLineNum();
    collision.name = optional_attribute(e, "name").value_or("");
    collision.group = optional_attribute(e, "group").value_or("");
    collision.origin = read_pose(unique_child(context_, e, "origin"));
    collision.geometry = read_geometry(required_child(context_, e, "geometry"));
    note_unknown_children(e, {"origin", "geometry"});
    return collision;
  }

  UrdfLink read_link(const XMLElement* e) {
    UrdfLink link;
    link.name = required_attribute(context_, e, "name");
    link.line = e->GetLineNum();
    if (const XMLElement* inertial = e->FirstChildElement("inertial")) {
      if (const XMLElement* second = inertial->NextSiblingElement("inertial")) {
        context_.warn_physics(second, "a second <inertial> (the first is on line " +
                                          std::to_string(inertial->GetLineNum()) + "); the first is used");
      }
      ignore_on_error(
          "the <inertial> is ignored and the link is massless", [&] { link.inertial = read_inertial(inertial); },
          /*physics=*/true);
      note_unknown_children(inertial, {"origin", "mass", "inertia"});
    }
    for (const XMLElement* child = e->FirstChildElement(); child; child = child->NextSiblingElement()) {
      if (named(child, "visual")) {
        ignore_on_error("the <visual> is ignored", [&] { link.visuals.push_back(read_visual(child)); });
      } else if (named(child, "collision")) {
        ignore_on_error("the <collision> is ignored", [&] { link.collisions.push_back(read_collision(child)); });
      } else if (!named(child, "inertial")) {
        context_.note_unsupported(child);
      }
    }
    return link;
  }

  // ---- joints ----

  UrdfJointType read_joint_type(const XMLElement* e, bool loop) const {
    const std::string text = required_attribute(context_, e, "type");
    const std::optional<UrdfJointType> type = joint_type_from_string(text);
    if (loop) {
      if (!type || *type == UrdfJointType::floating || *type == UrdfJointType::planar) {
        context_.fail(e, "unknown loop joint type " + quote_text(text) +
                             "; expected one of revolute, continuous, prismatic, fixed");
      }
    } else if (!type) {
      context_.fail(e, "unknown joint type " + quote_text(text) +
                           "; expected one of revolute, continuous, prismatic, fixed, floating, planar");
    }
    return *type;
  }

  Eigen::Vector3d read_axis(const XMLElement* joint, UrdfJointType type) {
    const XMLElement* axis_element = unique_child(context_, joint, "axis");
    if (axis_element == nullptr) return Eigen::Vector3d::UnitX();
    const Eigen::Vector3d axis = vector3_or(context_, axis_element, "xyz", Eigen::Vector3d::UnitX());
    if (!uses_axis(type)) return Eigen::Vector3d::UnitX();
    const double norm = axis.stableNorm();  // no under- or overflow for tiny or huge components
    if (!(norm > 0.0)) {
      context_.warn_physics(axis_element, "zero axis " + quote_text(axis_element->Attribute("xyz")) +
                                              "; the default axis (1, 0, 0) is used");
      return Eigen::Vector3d::UnitX();
    }
    return axis / norm;
  }

  std::string read_link_reference(const XMLElement* joint, const char* element_name) const {
    return required_attribute(context_, required_child(context_, joint, element_name), "link");
  }

  UrdfJoint read_joint(const XMLElement* e) {
    UrdfJoint joint;
    joint.name = required_attribute(context_, e, "name");
    joint.line = e->GetLineNum();
    joint.type = read_joint_type(e, /*loop=*/false);
    joint.parent = read_link_reference(e, "parent");
    joint.child = read_link_reference(e, "child");
    joint.origin = read_pose(unique_child(context_, e, "origin"));
    joint.axis = read_axis(e, joint.type);
    if (const XMLElement* limit = unique_child(context_, e, "limit")) {
      joint.limits.lower = optional_number(context_, limit, "lower");
      joint.limits.upper = optional_number(context_, limit, "upper");
      joint.limits.effort = optional_number(context_, limit, "effort");
      joint.limits.velocity = optional_number(context_, limit, "velocity");
      if (joint.limits.lower && joint.limits.upper && *joint.limits.lower > *joint.limits.upper) {
        context_.warn_physics(limit, "lower " + quote_text(limit->Attribute("lower")) + " is above upper " +
                                         quote_text(limit->Attribute("upper")) + "; the position limits are ignored");
        joint.limits.lower.reset();
        joint.limits.upper.reset();
      }
    }
    if (const XMLElement* dynamics = unique_child(context_, e, "dynamics")) {
      joint.dynamics.damping = non_negative_or_zero(dynamics, "damping");
      joint.dynamics.friction = non_negative_or_zero(dynamics, "friction");
    }
    if (const XMLElement* mimic = unique_child(context_, e, "mimic")) {
      joint.mimic = UrdfMimic{required_attribute(context_, mimic, "joint"),
                              optional_number(context_, mimic, "multiplier").value_or(1.0),
                              optional_number(context_, mimic, "offset").value_or(0.0)};
    }
    note_unknown_children(e, {"parent", "child", "origin", "axis", "limit", "dynamics", "mimic"});
    return joint;
  }

  UrdfLoopJoint read_loop_joint(const XMLElement* e) {
    UrdfLoopJoint loop;
    loop.name = required_attribute(context_, e, "name");
    loop.line = e->GetLineNum();
    loop.type = read_joint_type(e, /*loop=*/true);
    loop.axis = read_axis(e, loop.type);
    const XMLElement* link1 = required_child(context_, e, "link1");
    const XMLElement* link2 = required_child(context_, e, "link2");
    loop.link1 = required_attribute(context_, link1, "link");
    loop.link2 = required_attribute(context_, link2, "link");
    loop.link1_pose = read_pose(link1);
    loop.link2_pose = read_pose(link2);
    note_unknown_children(e, {"axis", "link1", "link2"});
    return loop;
  }

  SourceContext context_;
  fs::path base_dir_;
  PackageResolver packages_;
  std::vector<UrdfMaterial> robot_materials_;
  std::unordered_map<std::string, std::size_t> material_index_;
  std::unordered_map<std::string, UrdfMaterial> inline_materials_;
  std::vector<std::string> warnings_at_line_;
};

}  // namespace

UrdfDocument parse_urdf_string(std::string_view xml, const std::string& source_name,
                               const UrdfParseOptions& options) {
  fs::path base_dir;
  if (!options.base_directory.empty()) base_dir = fs::path(options.base_directory);
  return UrdfReader(source_name, options, base_dir).read(xml);
}

UrdfDocument parse_urdf_file(const std::string& path, const UrdfParseOptions& options) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw UrdfError(path + ": cannot read: is a directory; expected a URDF file", path, 0);
  }
  // A device (/dev/zero), FIFO or huge file would be read without end: refuse it up front.
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    throw UrdfError(path + ": cannot read: not a regular file; expected a URDF file", path, 0);
  if (const auto size = fs::file_size(path, ec); !ec && size > kMaxInputFileBytes)
    throw UrdfError(path + ": cannot read: " + std::to_string(size) + " bytes exceeds the limit of " +
                        std::to_string(kMaxInputFileBytes) + "; expected a URDF file",
                    path, 0);
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw UrdfError(path + ": cannot read: " + std::strerror(errno) + "; expected a readable URDF file", path, 0);
  }
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) {
    throw UrdfError(path + ": cannot read: I/O error; expected a readable URDF file", path, 0);
  }
  fs::path base_dir = fs::absolute(fs::path(path), ec).parent_path();
  return UrdfReader(path, options, base_dir).read(text.str());
}

}  // namespace robodyn
