// Atlas standing on flat ground in its nominal pose, as the balancing tests use it.
#pragma once

#include <memory>

#include "robodyn/contact/soft_contact.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/standing.h"
#include "models_dir.h"

namespace robodyn::testing {

struct AtlasScene {
  AtlasScene()
      : mechanism(mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf", {.floating = true})),
        contact(mechanism, contact_points_from_collisions(mechanism), {HalfSpace::ground()}, atlas_contact_model()),
        state(mechanism) {
    set_atlas_nominal_configuration(state);
    state.resize_s(contact.num_states());
    place_on_ground(state, contact);
  }
  Mechanism mechanism;
  SoftContact contact;
  MechanismState<double> state;
};

}  // namespace robodyn::testing
