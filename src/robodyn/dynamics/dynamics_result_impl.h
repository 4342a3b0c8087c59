// Definition of DynamicsResult<T>'s constructor; included by the explicit instantiations in
// dynamics_result.cc and by users who need other scalar types (docs/design.md#generic-scalars).
#pragma once

#include "robodyn/dynamics/dynamics_result.h"

namespace robodyn {

template <typename T>
DynamicsResult<T>::DynamicsResult(const Mechanism& m) {
  const int nv = m.nv(), nb = m.num_bodies();
  mass_matrix.setZero(nv, nv);
  bias.setZero(nv);
  vdot.setZero(nv);
  tau.setZero(nv);
  factor.setZero(nv, nv);
  rhs.setZero(nv);
  velocities.resize(nb);
  accelerations.resize(nb);
  body_forces.resize(nb);
  articulated_inertia.resize(nb);
  U.setZero(6, nv);
  D_inv.setZero(6, 6 * m.num_joints());
  u.setZero(nv);
}

}  // namespace robodyn
