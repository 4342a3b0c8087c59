// One loader for every model file a user brings: MJCF (.xml, .mjcf) through MuJoCo's
// compiler (mjcf_mechanism.h), anything else as URDF (robodyn/model/urdf_mechanism.h).
#pragma once

#include <string>

#include "robodyn/model/urdf_mechanism.h"

namespace robodyn {

/// True for the extensions read as MJCF (.xml, .mjcf, any case).
bool is_mjcf_path(const std::string& path);

/// The Mechanism of `path`, picked by extension. For MJCF, merge_fixed_joints applies and
/// `floating` is refused (MJCF declares its own free joints); the other URDF options are
/// ignored (MuJoCo has validated the inertias).
Mechanism mechanism_from_file(const std::string& path, const UrdfMechanismOptions& urdf_options = {});

}  // namespace robodyn
