// DynamicsResult<T>: outputs of the dynamics algorithms and the workspace they reuse, all
// preallocated for one Mechanism (docs/design.md#model-state-and-result, docs/design.md#performance: no allocation after construction).
#pragma once

#include <span>
#include <type_traits>
#include <vector>

#include "robodyn/model/mechanism.h"

namespace robodyn {

template <typename T>
struct DynamicsResult {
  explicit DynamicsResult(const Mechanism& mechanism);

  MatX<T> mass_matrix;  ///< M(q), nv × nv, symmetric (both triangles filled)
  VecX<T> bias;         ///< c(q, v) = C(q, v) v + g(q) − J_extᵀ w_ext, nv
  VecX<T> vdot;         ///< forward dynamics result, nv
  VecX<T> tau;          ///< inverse dynamics result, nv

  // Workspace (not part of the interface).
  MatX<T> factor;                          ///< tree-sparse LᵀDL factor of M (Featherstone 2005)
  VecX<T> rhs;                             ///< right-hand side of the solves
  std::vector<Motion<T>> velocities;       ///< per body (RNEA: body frame)
  std::vector<Motion<T>> accelerations;    ///< per body (RNEA: body frame; ABA: world)
  std::vector<Force<T>> body_forces;       ///< per body (RNEA: body frame; ABA: world)
  std::vector<Mat6<T>> articulated_inertia;  ///< ABA, per body, world
  Mat6X<T> U;                              ///< ABA: IA S per velocity coordinate
  MatX<T> D_inv;                           ///< ABA: (Sᵀ IA S)⁻¹ blocks per joint (6 × 6 each)
  VecX<T> u;                               ///< ABA: τ − Sᵀ p per velocity coordinate
};

/// A world-frame wrench per body (index = BodyId; entry 0, the world, is ignored), applied
/// to the body from outside; an empty span means none.
template <typename T>
using ExternalWrenches = std::span<const Force<T>>;

extern template struct DynamicsResult<double>;
extern template struct DynamicsResult<Dual>;

}  // namespace robodyn
