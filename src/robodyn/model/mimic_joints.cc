#include "robodyn/model/mimic_joints.h"

#include <cmath>

#include "robodyn/common/error.h"

namespace robodyn {
namespace {

JointId one_coordinate_joint(const Mechanism& m, const std::string& name, const std::string& mimic) {
  for (const Joint& j : m.joints())
    if (j.name == name) {
      if (j.type != JointType::revolute && j.type != JointType::prismatic)
        throw Error("mimic joint '" + mimic + "': joint '" + name + "' is " + joint_type_name(j.type) +
                    "; mimic couples revolute and prismatic joints only");
      return parent_joint(j.child);
    }
  throw Error("mimic joint '" + mimic + "': no moving joint named '" + name + "' (a fixed joint is merged away)");
}

}  // namespace

std::vector<MimicJoint> resolve_mimic_joints(const Mechanism& m, const std::vector<MimicJoint>& mimics) {
  std::vector<MimicJoint> out;
  std::vector<char> mimicking(m.num_joints(), 0);
  for (MimicJoint c : mimics) {
    c.joint_id = one_coordinate_joint(m, c.joint, c.joint);
    c.mimicked_id = one_coordinate_joint(m, c.mimicked, c.joint);
    if (c.joint_id == c.mimicked_id) throw Error("mimic joint '" + c.joint + "' mimics itself");
    if (!std::isfinite(c.multiplier) || !std::isfinite(c.offset))
      throw Error("mimic joint '" + c.joint + "': multiplier and offset must be finite");
    if (mimicking[c.joint_id]) throw Error("mimic joint '" + c.joint + "' has two <mimic> elements");
    mimicking[c.joint_id] = 1;
    out.push_back(c);
  }
  for (const MimicJoint& c : out)
    if (mimicking[c.mimicked_id])
      throw Error("mimic joint '" + c.joint + "' mimics '" + c.mimicked +
                  "', which mimics another joint; mimic the original joint instead");
  return out;
}

}  // namespace robodyn
