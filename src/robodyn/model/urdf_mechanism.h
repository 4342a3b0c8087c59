// Mechanism from a URDF file: the parsed UrdfDocument (urdf_parser.h) turned into a
// validated Mechanism — links become bodies, joints become tree joints, optionally a
// floating base, fixed joints merged by default (RigidBodyDynamics.jl's parse_urdf).
#pragma once

#include <string>

#include "robodyn/model/mechanism_builder.h"
#include "robodyn/model/urdf_parser.h"

namespace robodyn {

struct UrdfMechanismOptions {
  /// Attach the root link to the world by a floating joint named "<root>_to_world"
  /// (otherwise by a fixed joint of that name).
  bool floating = false;
  /// Merge fixed joints (the merged links stay as frames with their geometry).
  bool merge_fixed_joints = true;
  /// Physically invalid inertias of moving bodies are errors (false: warnings).
  bool strict_inertia = true;
  UrdfParseOptions parse;
};

/// Reads `path` and builds its Mechanism. Throws UrdfError ("FILE:LINE: …") for bad input,
/// including physically invalid inertias (pointing at the link's <inertial>).
Mechanism mechanism_from_urdf(const std::string& path, const UrdfMechanismOptions& options = {});

/// The same from a parsed document.
Mechanism mechanism_from_urdf_document(const UrdfDocument& document,
                                       const UrdfMechanismOptions& options = {});

}  // namespace robodyn
