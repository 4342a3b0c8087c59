#pragma once

#include "robodyn/common/error.h"
#include "robodyn/dynamics/mass_matrix.h"

namespace robodyn {

template <typename T>
void mass_matrix(MechanismState<T>& state, MatX<T>& M) {
  const Mechanism& m = state.mechanism();
  const int nv = m.nv();
  assert(M.rows() == nv && M.cols() == nv);
  const SpatialInertia<T>* composite = state.composite_inertias().data();
  const Mat6X<T>& S = state.S_W();
  const int* ancestors = m.dof_ancestors().data();
  const int* offsets = m.dof_ancestor_offsets().data();
  const BodyId* dof_body = m.dof_body().data();
  M.setZero();
  for (int k = 0; k < nv; ++k) {
    const SpatialInertia<T>& Ic = composite[dof_body[k]];
    const Vec3<T> w = S.col(k).template head<3>(), v = S.col(k).template tail<3>();
    Vec6<T> F;
    F.template head<3>() = Ic.I * w + Ic.h.cross(v);
    F.template tail<3>() = Ic.mass * v - Ic.h.cross(w);
    for (const int* p = ancestors + offsets[k]; p < ancestors + offsets[k + 1]; ++p) {
      const int i = *p;
      const T Mik = S.col(i).dot(F);
      M(i, k) = Mik;
      M(k, i) = Mik;
    }
  }
}

}  // namespace robodyn
