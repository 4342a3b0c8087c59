#pragma once

#include "robodyn/dynamics/inverse_dynamics.h"
#include "robodyn/dynamics/mass_matrix.h"

namespace robodyn {
namespace detail {

// The Newton–Euler passes; `vdot` may be null for v̇ = 0.
template <typename T>
void newton_euler(MechanismState<T>& state, DynamicsResult<T>& result, const T* vdot,
                  T* tau, std::type_identity_t<ExternalWrenches<T>> external) {
  const Mechanism& m = state.mechanism();
  state.update_velocities();
  const Mat6X<T>& S = state.S_W();
  const int nb = m.num_bodies();
  auto& a = result.accelerations;
  auto& f = result.body_forces;
  a[0] = Motion<T>(Vec3<T>::Zero(), Vec3<T>(-state.gravity()));
  for (int b = 1; b < nb; ++b) {
    const Joint& j = m.joint(b - 1);
    Motion<T> ab = a[m.parent_body(b)] + state.joint_bias_W(b);
    if (vdot != nullptr)
      for (int k = 0; k < j.nv; ++k) {
        ab.ang += S.col(j.v_index + k).template head<3>() * vdot[j.v_index + k];
        ab.lin += S.col(j.v_index + k).template tail<3>() * vdot[j.v_index + k];
      }
    a[b] = ab;
    const SpatialInertia<T>& I = state.inertia_W(b);
    const Motion<T>& V = state.V_WB(b);
    f[b] = I * ab + cross(V, I * V);
    if (!external.empty()) f[b] -= external[b];
  }
  for (int b = nb - 1; b > 0; --b) {
    const Joint& j = m.joint(b - 1);
    for (int k = 0; k < j.nv; ++k) {
      const auto s = S.col(j.v_index + k);
      tau[j.v_index + k] = s.template head<3>().dot(f[b].ang) + s.template tail<3>().dot(f[b].lin);
    }
    f[m.parent_body(b)] += f[b];
  }
}

}  // namespace detail

template <typename T>
void inverse_dynamics(MechanismState<T>& state, DynamicsResult<T>& result,
                      const VecX<T>& vdot, VecX<T>& tau,
                      std::type_identity_t<ExternalWrenches<T>> external) {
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
