// The model module's map (docs/design.md#module-habits).
//
// Types:     Mechanism (immutable structure and parameters), MechanismBuilder, BuildOptions,
//            Joint / JointSpec / JointType / JointLimits, LoopJoint, Body, Frame, Visual,
//            Collision, Geometry.
// Building:  MechanismBuilder::add_body / add_joint / add_frame / build;
//            mechanism_from_urdf (urdf_mechanism.h); random_tree_mechanism (tests, benchmarks).
// Joints:    joint_transform, velocity_to_configuration_derivative,
//            configuration_derivative_to_velocity, normalize_configuration,
//            zero_configuration, random_configuration (joint_kinematics.h).
// Editing:   attach, remove_joint, replace_joint, submechanism, reroot, maximal_coordinates,
//            each returning a new Mechanism, with a StateMap between the two
//            (mechanism_editing.h); URDF out: mechanism_to_urdf, write_urdf (urdf_writer.h).
// Look-ups:  Mechanism::find_body / find_joint / find_frame throw with the closest names.
#pragma once

#include "robodyn/model/geometry.h"
#include "robodyn/model/joint.h"
#include "robodyn/model/joint_kinematics.h"
#include "robodyn/model/mechanism.h"
#include "robodyn/model/mechanism_builder.h"
#include "robodyn/model/mechanism_editing.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/model/urdf_writer.h"
