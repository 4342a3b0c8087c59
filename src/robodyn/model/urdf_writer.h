// Writing a Mechanism back to URDF: links with their (merged) inertias, visuals and
// collisions; joints with origins, axes, limits and damping; extra frames as massless links
// on fixed joints (so they come back as frames); loop joints as Drake <loop_joint> tags.
// Numbers are written with 17 significant digits, so read → write → read is exact up to
// the rotation ↔ rpy round trip (~1e-16).
#pragma once

#include <string>

#include "robodyn/model/mechanism.h"

namespace robodyn {

struct UrdfWriteOptions {
  /// Write a root joint from the world (the floating or fixed joint that mechanism_from_urdf
  /// adds as "<root>_to_world") instead of leaving it to the reader's `floating` option.
  /// URDF cannot hold a floating root joint's attachment to nothing, so by default it is
  /// left out; a Mechanism whose world has several children or non-root joints gets a link
  /// named "world" instead.
  bool include_root_joint = false;
};

/// The URDF text of `mechanism`. Throws robodyn::Error for what URDF cannot express
/// (spherical joints).
std::string mechanism_to_urdf(const Mechanism& mechanism, const UrdfWriteOptions& options = {});

/// Writes mechanism_to_urdf to `path` (robodyn::Error if the file cannot be written).
void write_urdf(const Mechanism& mechanism, const std::string& path, const UrdfWriteOptions& options = {});

}  // namespace robodyn
