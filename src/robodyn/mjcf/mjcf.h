// The mjcf module's map (docs/design.md#module-habits; docs/mjcf.md).
//
// Loading:     mechanism_from_file (MJCF by extension, else URDF), mechanism_from_mjcf,
//              mjcf_model (the Mechanism and MuJoCo's coordinate addresses), mjcf_available.
// Coordinates: q/v/vdot/tau from and to MuJoCo's qpos/qvel/qacc/qfrc, velocity_map.
#pragma once

#include "robodyn/mjcf/mjcf_coordinates.h"
#include "robodyn/mjcf/mjcf_mechanism.h"
#include "robodyn/mjcf/model_file.h"
