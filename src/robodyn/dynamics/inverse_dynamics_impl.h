#pragma once

#include "robodyn/dynamics/inverse_dynamics.h"
#include "robodyn/dynamics/kernels.h"
#include "robodyn/dynamics/mass_matrix.h"

namespace robodyn {
namespace detail {

// Motion m_P in parent coordinates → child coordinates, with X_PB = (R, p):
// ω_B = Rᵀ ω, v_B = Rᵀ (v − p × ω).
template <typename T>
inline Motion<T> motion_to_child(const Transform<T>& X_PB, const Motion<T>& m) {
  return Motion<T>(X_PB.R.transpose() * m.ang, X_PB.R.transpose() * (m.lin - X_PB.p.cross(m.ang)));
}

// Force f_B in child coordinates → parent coordinates: n_P = R n + p × (R f), f_P = R f.
template <typename T>
inline Force<T> force_to_parent(const Transform<T>& X_PB, const Force<T>& f) {
  const Vec3<T> lin = kernels::mul3(X_PB.R, f.lin);
  return Force<T>(kernels::mul3(X_PB.R, f.ang) + X_PB.p.cross(lin), lin);
}

// The Newton–Euler passes in body coordinates (Featherstone Table 5.1): only the
// parent-to-child transforms are needed, never the world poses. `vdot` may be null for
// v̇ = 0. result.accelerations and result.body_forces hold body-frame values afterwards.
template <typename T>
void newton_euler(MechanismState<T>& state, DynamicsResult<T>& result, const T* vdot,
                  T* tau, ExternalWrenches<T> external) {
  const Mechanism& m = state.mechanism();
  state.update_joint_transforms();
  const int nb = m.num_bodies();
  const int* parent = m.parent_bodies().data();
  const int* v_index = m.body_v_index().data();
  const int* nv = m.body_nv().data();
  const T* v = state.v().data();
  auto& a = result.accelerations;
  auto& f = result.body_forces;
  auto& V = result.velocities;
  V[0] = Motion<T>();
  a[0] = Motion<T>(Vec3<T>::Zero(), Vec3<T>(-state.gravity()));
  for (int b = 1; b < nb; ++b) {
    const Transform<T>& X = state.X_parent_child(b);
    const Mat6<T>& S = state.S_child(b);
    Vec6<T> vj = Vec6<T>::Zero();
    Vec6<T> aj = Vec6<T>::Zero();
    for (int k = 0; k < nv[b]; ++k) {
      vj += S.col(k) * v[v_index[b] + k];
      if (vdot != nullptr) aj += S.col(k) * vdot[v_index[b] + k];
    }
    const Motion<T> Vj(vj);
    V[b] = motion_to_child(X, V[parent[b]]) + Vj;
    a[b] = motion_to_child(X, a[parent[b]]) + Motion<T>(aj) + V[b].cross(Vj);
    const SpatialInertia<T>& I = state.body_inertia(b);
    f[b] = I * a[b] + cross(V[b], I * V[b]);
    if (!external.empty()) {
      const Transform<T>& X_WB = state.X_WB(b);
      f[b] -= transform(external[b], X_WB.inverse());
    }
  }
  for (int b = nb - 1; b > 0; --b) {
    const Mat6<T>& S = state.S_child(b);
    for (int k = 0; k < nv[b]; ++k)
      tau[v_index[b] + k] = S.col(k).template head<3>().dot(f[b].ang) + S.col(k).template tail<3>().dot(f[b].lin);
    if (parent[b] != 0) f[parent[b]] += force_to_parent(state.X_parent_child(b), f[b]);
  }
}

}  // namespace detail

template <typename T>
void inverse_dynamics(MechanismState<T>& state, DynamicsResult<T>& result, const VecX<T>& vdot,
                      VecX<T>& tau, std::type_identity_t<ExternalWrenches<T>> external) {
  detail::newton_euler(state, result, vdot.data(), tau.data(), external);
}

template <typename T>
void dynamics_bias(MechanismState<T>& state, DynamicsResult<T>& result, VecX<T>& c,
                   std::type_identity_t<ExternalWrenches<T>> external) {
  detail::newton_euler<T>(state, result, nullptr, c.data(), external);
}

template <typename T>
void mass_matrix_and_bias(MechanismState<T>& state, DynamicsResult<T>& result,
                          std::type_identity_t<ExternalWrenches<T>> external) {
  detail::newton_euler<T>(state, result, nullptr, result.bias.data(), external);
  mass_matrix(state, result.mass_matrix);
}

}  // namespace robodyn
