#pragma once

#include "robodyn/dynamics/momentum.h"

namespace robodyn {
namespace detail {

// Momentum about `point` from momentum about the world origin: shift of the moment.
template <typename T>
Force<T> shift_to_point(const Force<T>& h, const Vec3<T>& point) {
  return Force<T>(h.ang - point.cross(h.lin), h.lin);
}

}  // namespace detail

template <typename T>
Vec3<T> center_of_mass(MechanismState<T>& state) {
  const SpatialInertia<T>& I = state.composite_inertia_W(0);
  return I.h / I.mass;
}

template <typename T>
Vec3<T> center_of_mass_velocity(MechanismState<T>& state) {
  return momentum(state).lin / state.composite_inertia_W(0).mass;
}

template <typename T>
Momentum<T> momentum(MechanismState<T>& state) {
  Momentum<T> h;
  const auto& V = state.world_twists();
  const auto& I = state.world_inertias();
  for (int b = 1; b < state.mechanism().num_bodies(); ++b) h += I[b] * V[b];
  return h;
}

template <typename T>
void momentum_matrix(MechanismState<T>& state, Mat6X<T>& A) {
  const Mechanism& m = state.mechanism();
  A.resize(6, m.nv());
  const Mat6X<T>& S = state.S_W();
  const auto& composite = state.composite_inertias();
  for (int k = 0; k < m.nv(); ++k) {
    const SpatialInertia<T>& Ic = composite[m.dof_body()[k]];
    const Vec3<T> w = S.col(k).template head<3>(), v = S.col(k).template tail<3>();
    A.col(k).template head<3>() = Ic.I * w + Ic.h.cross(v);
    A.col(k).template tail<3>() = Ic.mass * v - Ic.h.cross(w);
  }
}

template <typename T>
void centroidal_momentum_matrix(MechanismState<T>& state, Mat6X<T>& A_G) {
  momentum_matrix(state, A_G);
  const Vec3<T> c = center_of_mass(state);
  for (int k = 0; k < A_G.cols(); ++k)
    A_G.col(k).template head<3>() -= c.cross(Vec3<T>(A_G.col(k).template tail<3>()));
}

template <typename T>
Force<T> momentum_rate_bias(MechanismState<T>& state) {
  // d/dt Σ I_b V_b at v̇ = 0 = Σ I_b a_b + V_b ×* (I_b V_b) with a_b the bias accelerations.
  Force<T> hdot;
  for (int b = 1; b < state.mechanism().num_bodies(); ++b) {
    const SpatialInertia<T>& I = state.inertia_W(b);
    const Motion<T>& V = state.V_WB(b);
    hdot += I * state.bias_acceleration_W(b) + cross(V, I * V);
  }
  return hdot;
}

template <typename T>
Force<T> centroidal_momentum_rate_bias(MechanismState<T>& state) {
  // h_G = h_ang − c × h_lin, so ḣ_G = ḣ_ang − c × ḣ_lin − ċ × h_lin and ċ ∥ h_lin: the last
  // term vanishes.
  return detail::shift_to_point(momentum_rate_bias(state), center_of_mass(state));
}

template <typename T>
T kinetic_energy(MechanismState<T>& state) {
  T ke(0);
  for (int b = 1; b < state.mechanism().num_bodies(); ++b)
    ke += state.inertia_W(b).kinetic_energy(state.V_WB(b));
  return ke;
}

template <typename T>
T gravitational_potential_energy(MechanismState<T>& state) {
  const SpatialInertia<T>& I = state.composite_inertia_W(0);
  return -state.gravity().dot(I.h);
}

}  // namespace robodyn
