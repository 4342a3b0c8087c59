// set_random_state: defined in a header because it is a template on the generator.
#pragma once

#include "robodyn/model/joint_kinematics.h"

namespace robodyn {

template <typename Rng>
void set_random_state(MechanismState<double>& state, Rng& rng) {
  VecX<double>& q = state.mutable_q();
  for (const Joint& j : state.mechanism().joints()) random_configuration(j, rng, q.data() + j.q_index);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  VecX<double>& v = state.mutable_v();
  for (int i = 0; i < v.size(); ++i) v[i] = u(rng);
}

}  // namespace robodyn
