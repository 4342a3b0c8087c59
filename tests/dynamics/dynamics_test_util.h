// Shared helpers for the dynamics tests: random mechanisms of every joint type and Dual
// copies of double states.
#pragma once

#include <random>

#include "robodyn/dynamics/dynamics.h"
#include "robodyn/model/random_mechanism.h"

namespace robodyn::testing {

/// Every joint type, fixed ones included (merged by default), below a fixed or floating base.
inline Mechanism mixed_tree(std::uint64_t seed, bool floating) {
  using J = JointType;
  return random_tree_mechanism({J::revolute, J::revolute, J::prismatic, J::fixed, J::revolute,
                                J::planar, J::spherical, J::revolute, J::fixed, J::prismatic,
                                J::revolute, J::floating, J::revolute},
                               seed, floating);
}

/// Revolute and prismatic only (q̇ = v), for identities that differentiate in q.
inline Mechanism chain_tree(std::uint64_t seed) {
  using J = JointType;
  return random_tree_mechanism({J::revolute, J::prismatic, J::revolute, J::revolute, J::prismatic,
                                J::revolute, J::revolute, J::fixed, J::revolute},
                               seed, false);
}

inline VecX<Dual> to_dual(const VecX<double>& x) {
  VecX<Dual> out(x.size());
  for (int i = 0; i < x.size(); ++i) out[i] = Dual(x[i]);
  return out;
}

inline VecX<double> derivative(const VecX<Dual>& x) {
  VecX<double> out(x.size());
  for (int i = 0; i < x.size(); ++i) out[i] = x[i].d;
  return out;
}

inline VecX<double> value(const VecX<Dual>& x) {
  VecX<double> out(x.size());
  for (int i = 0; i < x.size(); ++i) out[i] = x[i].v;
  return out;
}

}  // namespace robodyn::testing
