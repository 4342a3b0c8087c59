// Small helpers of the URDF document types: rpy rotations, inertia matrices, name look-ups.
#include "robodyn/model/urdf_document.h"

#include <cmath>

namespace robodyn {

Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy) {
  const double cr = std::cos(rpy[0]), sr = std::sin(rpy[0]);
  const double cp = std::cos(rpy[1]), sp = std::sin(rpy[1]);
  const double cy = std::cos(rpy[2]), sy = std::sin(rpy[2]);
  Eigen::Matrix3d R;  // Rz(yaw) * Ry(pitch) * Rx(roll), multiplied out
  R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
       sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
       -sp,     cp * sr,                cp * cr;
  return R;
}

Eigen::Matrix3d UrdfPose::rotation() const { return rotation_from_rpy(rpy); }

Eigen::Matrix3d UrdfInertial::inertia_about_com() const {
  Eigen::Matrix3d I;
  I << ixx, ixy, ixz,
       ixy, iyy, iyz,
       ixz, iyz, izz;
  return I;
}

std::string_view to_string(UrdfJointType type) {
  switch (type) {
    case UrdfJointType::revolute: return "revolute";
    case UrdfJointType::continuous: return "continuous";
    case UrdfJointType::prismatic: return "prismatic";
    case UrdfJointType::fixed: return "fixed";
    case UrdfJointType::floating: return "floating";
    case UrdfJointType::planar: return "planar";
  }
  return "unknown";
}

std::optional<std::size_t> UrdfDocument::find_link(std::string_view name) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == name) return i;
  }
  return std::nullopt;
}

std::optional<std::size_t> UrdfDocument::find_joint(std::string_view name) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == name) return i;
  }
  return std::nullopt;
}

}  // namespace robodyn
