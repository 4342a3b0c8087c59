// The small mechanism the fuzz targets that need one share: a two-link arm on a floating base
// (URDF in this file, so a target depends on no data file). One revolute joint, "elbow".
#pragma once

#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/model/urdf_parser.h"

namespace robodyn::fuzz {

inline const Mechanism& floating_arm() {
  static const char* kArm = R"(<robot name="arm">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="link"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="elbow" type="revolute"><parent link="base"/><child link="link"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
</robot>)";
  static const Mechanism m = [] {
    UrdfParseOptions parse;
    parse.use_package_path_environment = false;
    return mechanism_from_urdf_document(parse_urdf_string(kArm, "arm.urdf", parse), {.floating = true});
  }();
  return m;
}

}  // namespace robodyn::fuzz
