// The spatial module's map (docs/design.md#module-habits): include this to get all of it.
//
// Types:    Transform<T> (X_AB = R, p), Motion<T> (= Twist, SpatialAcceleration),
//           Force<T> (= Wrench, Momentum), SpatialInertia<T> (10 parameters), FrameTag.
// Rotation: quaternion_to_rotation, rotation_to_quaternion, quaternion_multiply,
//           rpy_to_rotation, rotation_to_rpy, axis_angle_to_rotation, so3_exp, so3_log,
//           so3_right_jacobian_inverse, so3_left_jacobian.
// Spatial:  Motion::cross (×ₘ), cross(Motion, Force) (×*), transform(x, X_AB) for motions,
//           forces and inertias, SpatialInertia * Motion, kinetic_energy.
// SE(3):    se3_exp, se3_log.
#pragma once

#include "robodyn/spatial/frame_tag.h"
#include "robodyn/spatial/rotation.h"
#include "robodyn/spatial/se3.h"
#include "robodyn/spatial/spatial_inertia.h"
#include "robodyn/spatial/spatial_vectors.h"
#include "robodyn/spatial/transform.h"
#include "robodyn/spatial/types.h"
