// The Atlas balancing scene, the one place that builds it: AtlasRobot.jl's contact model and
// nominal stance, and the robot floating on flat ground on its 12 foot points. The command
// line, the tests, the examples, the benchmarks and the Python package all use this scene,
// so a change to the stance or the contact law changes every one of them.
#pragma once

#include <string>

#include "robodyn/contact/soft_contact.h"
#include "robodyn/model/mechanism.h"

namespace robodyn::scenarios {

/// The contact model AtlasRobot.jl uses (and the paper's Atlas simulations): Hunt–Crossley
/// k = 500e3, α = 0.2, n = 1.5; viscoelastic Coulomb μ = 0.8, k_f = 20e3, b = 100.
SoftContactModel atlas_contact_model();

/// AtlasRobot.jl's setnominal!: zero configuration; knees *_leg_kny 1.1, hip and ankle pitch
/// *_leg_hpy, *_leg_aky −0.55; l_arm_shx −1.2, r_arm_shx 1.2; elbows *_arm_ely π/2,
/// l_arm_elx 0.2, r_arm_elx −0.2; floating base at identity and z = 0.85. Joints the model
/// lacks are skipped; returns how many of the 12 named joints were set.
int set_atlas_nominal_configuration(MechanismState<double>& state);

/// models/atlas/atlas.urdf under the working directory, else next to the executable's
/// build or install tree; robodyn::Error naming the places tried.
std::string default_atlas_urdf();

/// Atlas floating on flat ground: its 12 foot points (the zero-radius collision spheres),
/// atlas_contact_model(), the nominal configuration placed on the ground at rest
/// (place_on_ground). Not movable (the contact and the state point at the mechanism).
struct AtlasScene {
  /// robodyn::Error if the URDF cannot be read or has no contact points.
  explicit AtlasScene(const std::string& urdf = default_atlas_urdf());
  AtlasScene(const AtlasScene&) = delete;
  AtlasScene& operator=(const AtlasScene&) = delete;
  Mechanism mechanism;
  SoftContact contact;
  MechanismState<double> state;  ///< the initial state (s sized for the contact)
};

}  // namespace robodyn::scenarios
