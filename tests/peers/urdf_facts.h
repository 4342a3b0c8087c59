// Facts read straight from a URDF with tinyxml2, independent of MuJoCo and of robodyn's
// own parser, so the peer's tests have an oracle that neither of them wrote.
#pragma once

#include <tinyxml2.h>

#include <Eigen/Dense>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace robodyn::peers::testing {

struct UrdfInertial {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the CoM, link-frame axes
};

struct UrdfJoint {
  std::string name, type, parent, child;
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
};

struct UrdfFacts {
  std::vector<std::string> links;
  std::map<std::string, UrdfInertial> inertials;  // links with an <inertial>
  std::vector<UrdfJoint> joints;                  // in file order

  const UrdfJoint& joint(const std::string& name) const {
    for (const auto& j : joints) {
      if (j.name == name) return j;
    }
    throw std::runtime_error("no joint " + name);
  }
  double total_mass() const {
    double m = 0;
    for (const auto& [name, in] : inertials) m += in.mass;
    return m;
  }
  std::string root_link() const {
    std::set<std::string> children;
    for (const auto& j : joints) children.insert(j.child);
    for (const auto& l : links) {
      if (!children.count(l)) return l;
    }
    throw std::runtime_error("no root link");
  }
  /// Links reachable from `link` through fixed joints only (including `link`).
  std::set<std::string> welded_to(const std::string& link) const {
    std::set<std::string> out{link};
    bool grew = true;
    while (grew) {
      grew = false;
      for (const auto& j : joints) {
        if (j.type == "fixed" && out.count(j.parent) && !out.count(j.child)) {
          out.insert(j.child);
          grew = true;
        }
      }
    }
    return out;
  }
  /// Moving (non-fixed) joints in file order.
  std::vector<const UrdfJoint*> moving_joints() const {
    std::vector<const UrdfJoint*> out;
    for (const auto& j : joints) {
      if (j.type != "fixed") out.push_back(&j);
    }
    return out;
  }
};

inline Eigen::Vector3d parse_vec3(const char* text, Eigen::Vector3d fallback) {
  if (!text) return fallback;
  std::istringstream s(text);
  Eigen::Vector3d v;
  s >> v[0] >> v[1] >> v[2];
  return v;
}

/// URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
inline Eigen::Matrix3d rpy_to_matrix(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

inline UrdfFacts read_urdf_facts(const std::string& path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error("cannot read " + path);
  }
  UrdfFacts facts;
  const auto* robot = doc.RootElement();
  for (auto* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    facts.links.push_back(l->Attribute("name"));
    if (const auto* in = l->FirstChildElement("inertial")) {
      UrdfInertial u;
      u.mass = in->FirstChildElement("mass")->DoubleAttribute("value");
      Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
      if (const auto* o = in->FirstChildElement("origin")) {
        u.com = parse_vec3(o->Attribute("xyz"), Eigen::Vector3d::Zero());
        R = rpy_to_matrix(parse_vec3(o->Attribute("rpy"), Eigen::Vector3d::Zero()));
      }
      const auto* i = in->FirstChildElement("inertia");
      Eigen::Matrix3d I;
      I << i->DoubleAttribute("ixx"), i->DoubleAttribute("ixy"), i->DoubleAttribute("ixz"),
          i->DoubleAttribute("ixy"), i->DoubleAttribute("iyy"), i->DoubleAttribute("iyz"),
          i->DoubleAttribute("ixz"), i->DoubleAttribute("iyz"), i->DoubleAttribute("izz");
      u.inertia = R * I * R.transpose();
      facts.inertials[l->Attribute("name")] = u;
    }
  }
  for (auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    UrdfJoint u;
    u.name = j->Attribute("name");
    u.type = j->Attribute("type");
    u.parent = j->FirstChildElement("parent")->Attribute("link");
    u.child = j->FirstChildElement("child")->Attribute("link");
    if (const auto* o = j->FirstChildElement("origin")) {
      u.xyz = parse_vec3(o->Attribute("xyz"), Eigen::Vector3d::Zero());
      u.rpy = parse_vec3(o->Attribute("rpy"), Eigen::Vector3d::Zero());
    }
    if (const auto* a = j->FirstChildElement("axis")) {
      u.axis = parse_vec3(a->Attribute("xyz"), Eigen::Vector3d::UnitX());
    }
    facts.joints.push_back(u);
  }
  return facts;
}

}  // namespace robodyn::peers::testing
