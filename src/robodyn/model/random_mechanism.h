// Seeded random mechanisms for tests and benchmarks (RigidBodyDynamics.jl's
// rand_tree_mechanism): each new body hangs from a uniformly chosen earlier body through a
// joint of the requested type, with a random joint pose, axis and physical inertia.
#pragma once

#include <cstdint>
#include <vector>

#include "robodyn/model/mechanism_builder.h"

namespace robodyn {

/// `joint_types[i]` is the type of the joint of body i + 1. With `floating_root` the first
/// body is attached to the world by a floating joint and the rest hang below it.
Mechanism random_tree_mechanism(const std::vector<JointType>& joint_types, std::uint64_t seed,
                                bool floating_root = false, const BuildOptions& options = {});

/// A random physically valid inertia (mass in [0.5, 2.5] kg, CoM within 0.5 m).
SpatialInertia<double> random_inertia(std::uint64_t seed);

}  // namespace robodyn
