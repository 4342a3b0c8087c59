// The Atlas balancing scene: AtlasRobot.jl's contact model and nominal stance, and the robot
// floating on flat ground on its 12 foot points, as the balancing commands (robodyn balance,
// sim-server, balance-controller), their tests and benchmarks build it.
#pragma once

#include <string>

#include "robodyn/contact/soft_contact.h"
#include "robodyn/sim/standing.h"
#include "robodyn/model/mechanism.h"

namespace robodyn::scenarios {

/// AtlasRobot.jl's contact model (contact/contact_model.h) and nominal stance (sim/standing.h),
/// under this layer's name. They are still defined down there: moving them here changes
/// headers that nearly every file includes, which is left for a tree-wide rebuild.
using robodyn::atlas_contact_model;
using robodyn::set_atlas_nominal_configuration;

/// models/atlas/atlas.urdf under the working directory, else next to the executable's
/// build or install tree; robodyn::Error naming the places tried.
std::string default_atlas_urdf();

/// Atlas floating on flat ground: its 12 foot points (the zero-radius collision spheres),
/// atlas_contact_model(), the nominal configuration placed on the ground at rest
/// (place_on_ground). Not movable (the contact and the state point at the mechanism).
struct AtlasScene {
  /// robodyn::Error if the URDF cannot be read or has no contact points. `model`: the foot
  /// contact's law (batch runs vary it).
  explicit AtlasScene(const std::string& urdf = default_atlas_urdf(),
                      const SoftContactModel& model = atlas_contact_model());
  AtlasScene(const AtlasScene&) = delete;
  AtlasScene& operator=(const AtlasScene&) = delete;
  Mechanism mechanism;
  SoftContact contact;
  MechanismState<double> state;  ///< the initial state (s sized for the contact)
};

}  // namespace robodyn::scenarios
