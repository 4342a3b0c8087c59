// The Atlas scene of the scenarios layer (Atlas on flat ground on its 12 foot points, nominal
// pose, feet at their static penetration) read from the models folder of the source tree.
#pragma once

#include <string>

#include "robodyn/scenarios/atlas_scene.h"

namespace robodyn::testing {

struct AtlasScene : scenarios::AtlasScene {
  AtlasScene() : scenarios::AtlasScene(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf") {}
};

}  // namespace robodyn::testing
