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
  /// Physics warnings are errors: what the file says that urdfdom accepts but physics does
  /// not (UrdfDocument::physics_warnings: defaulted or ignored inertias, lower > upper limits,
  /// negative damping, zero axes) and the builder's physics problems (mechanism_physics.h:
  /// inadmissible inertias, singular joints). false (the default, as urdfdom and Pinocchio):
  /// they are warnings in Mechanism::warnings(), after the file's other warnings.
  bool strict = false;
  UrdfParseOptions parse;
};

/// Reads `path` and builds its Mechanism. Throws UrdfError ("FILE:LINE: …") for bad input and,
/// with `strict`, for the first physics warning (pointing at the element or the link's
/// <inertial>). The Mechanism's warnings() hold the document's warnings, then the builder's.
Mechanism mechanism_from_urdf(const std::string& path, const UrdfMechanismOptions& options = {});

/// The same from a parsed document.
Mechanism mechanism_from_urdf_document(const UrdfDocument& document,
                                       const UrdfMechanismOptions& options = {});

}  // namespace robodyn
