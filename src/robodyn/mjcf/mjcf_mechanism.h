// Mechanism from MuJoCo's MJCF, through MuJoCo's own compiler (Debian's libmujoco 2.2.2):
// mj_loadXML compiles the file into an mjModel — defaults, includes, inertias from geometry,
// everything MuJoCo does — and the compiled bodies, joints, inertias, sites and geoms become
// a robodyn Mechanism, so what MuJoCo compiles, robodyn reads identically. Conventions and
// the coordinate maps (mjcf_coordinates.h) are in docs/mjcf.md.
#pragma once

#include <string>
#include <vector>

#include "robodyn/model/mechanism.h"

namespace robodyn {

/// Where one MuJoCo joint lives in both coordinate systems.
struct MjcfJointMap {
  JointType type = JointType::revolute;  ///< revolute (hinge), prismatic (slide), spherical (ball), floating (free)
  std::string name;                      ///< the robodyn joint (MuJoCo's name, or "joint<id>")
  int q_index = 0, v_index = 0;          ///< first robodyn coordinate
  int qpos_address = 0, dof_address = 0; ///< first MuJoCo coordinate (jnt_qposadr, jnt_dofadr)
  double qpos0 = 0.0;                    ///< hinge/slide: MuJoCo's reference, qpos = q + qpos0
};

struct MjcfModel {
  Mechanism mechanism;
  std::vector<MjcfJointMap> joints;  ///< one per MuJoCo joint, in MuJoCo's order
  int nq = 0, nv = 0;                ///< MuJoCo's (equal to the Mechanism's)
};

struct MjcfOptions {
  /// Merge welded bodies (no joint) into their parents, kept as frames (as for URDF).
  bool merge_fixed_joints = true;
  /// Inadmissible inertias of moving bodies are errors (false: warnings).
  bool strict_inertia = true;
};

/// Compiles `path` with MuJoCo and converts the result. Throws robodyn::Error with
/// MuJoCo's own message when MuJoCo cannot compile the file, or naming what robodyn cannot
/// represent.
MjcfModel mjcf_model(const std::string& path, const MjcfOptions& options = {});

/// The Mechanism alone.
Mechanism mechanism_from_mjcf(const std::string& path, const MjcfOptions& options = {});

/// True when robodyn was built with MuJoCo (libmujoco-dev); otherwise the functions above
/// throw saying so.
bool mjcf_available();

}  // namespace robodyn
