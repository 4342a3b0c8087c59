// The floating-base Atlas that robodyn's rows are measured on, with the shared state pool
// (atlas_states.h): next(k) loads state k mod pool into `state`, invalidating every cache.
#pragma once

#include "atlas_states.h"
#include "robodyn/dynamics/mechanism_state.h"
#include "robodyn/model/urdf_mechanism.h"

namespace robodyn::bench {

struct RobodynAtlasPool {
  Mechanism mechanism = mechanism_from_urdf(atlas_urdf(), {.floating = true});
  MechanismState<double> state{mechanism};
  std::vector<DynamicsSample> samples = random_floating_samples(mechanism.nv() - 6);
  const DynamicsSample& next(std::size_t& k) {
    const DynamicsSample& s = samples[k++ % samples.size()];
    state.mutable_q() = s.q;
    state.mutable_v() = s.v;
    return s;
  }
};

}  // namespace robodyn::bench
