// Resolution and checks of URDF <mimic> couplings when a Mechanism is built (joint.h's
// MimicJoint): both joints exist after merging, have one coordinate each (revolute or
// prismatic), differ, and no joint mimics twice or mimics a mimicking joint; the multiplier
// and offset are finite.
#pragma once

#include <vector>

#include "robodyn/model/mechanism.h"

namespace robodyn {

/// The couplings with their joint ids in `m`; robodyn::Error naming the joint otherwise.
std::vector<MimicJoint> resolve_mimic_joints(const Mechanism& m, const std::vector<MimicJoint>& mimics);

}  // namespace robodyn
