#include "robodyn/model/joint.h"

namespace robodyn {

const char* joint_type_name(JointType type) {
  switch (type) {
    case JointType::fixed: return "fixed";
    case JointType::revolute: return "revolute";
    case JointType::prismatic: return "prismatic";
    case JointType::floating: return "floating";
    case JointType::planar: return "planar";
    case JointType::spherical: return "spherical";
  }
  return "?";
}

int joint_nq(JointType type) {
  switch (type) {
    case JointType::fixed: return 0;
    case JointType::revolute: case JointType::prismatic: return 1;
    case JointType::floating: return 7;
    case JointType::planar: return 3;
    case JointType::spherical: return 4;
  }
  return 0;
}

int joint_nv(JointType type) {
  switch (type) {
    case JointType::fixed: return 0;
    case JointType::revolute: case JointType::prismatic: return 1;
    case JointType::floating: return 6;
    case JointType::planar: return 3;
    case JointType::spherical: return 3;
  }
  return 0;
}

}  // namespace robodyn
