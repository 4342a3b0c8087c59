// Centre of mass, momentum, momentum matrices and energies.
// References: Orin, Goswami & Lee, "Centroidal dynamics of a humanoid robot", Autonomous
// Robots 35 (2013) (centroidal momentum matrix A_G and its bias Ȧ_G v); Featherstone,
// "Rigid Body Dynamics Algorithms" (2008), §2.13 (momentum I V) and §9 (energy).
// World-frame quantities are about the world origin in world coordinates; "centroidal"
// ones are about the centre of mass with world axes.
#pragma once

#include "robodyn/dynamics/dynamics_result.h"
#include "robodyn/dynamics/mechanism_state.h"

namespace robodyn {

/// Centre of mass of all bodies in world [m]; its velocity [m/s].
template <typename T> Vec3<T> center_of_mass(MechanismState<T>& state);
template <typename T> Vec3<T> center_of_mass_velocity(MechanismState<T>& state);

/// Total momentum h = Σ I_b V_b (world origin, world axes).
template <typename T> Momentum<T> momentum(MechanismState<T>& state);

/// A (6 × nv) with A v = momentum(state), world origin.
template <typename T> void momentum_matrix(MechanismState<T>& state, Mat6X<T>& A);

/// A_G (6 × nv) with A_G v = momentum about the centre of mass (world axes).
template <typename T> void centroidal_momentum_matrix(MechanismState<T>& state, Mat6X<T>& A_G);

/// Ȧ v about the world origin: the rate of momentum at v̇ = 0 (no gravity), as a wrench.
template <typename T> Force<T> momentum_rate_bias(MechanismState<T>& state);

/// Ȧ_G v about the centre of mass: the centroidal momentum rate at v̇ = 0.
template <typename T> Force<T> centroidal_momentum_rate_bias(MechanismState<T>& state);

/// ½ vᵀ M v [J], and −Σ m_b g·c_b [J] (zero at the world origin).
template <typename T> T kinetic_energy(MechanismState<T>& state);
template <typename T> T gravitational_potential_energy(MechanismState<T>& state);

#define ROBODYN_DECLARE_MOMENTUM(T)                                              \
  extern template Vec3<T> center_of_mass(MechanismState<T>&);                     \
  extern template Vec3<T> center_of_mass_velocity(MechanismState<T>&);            \
  extern template Momentum<T> momentum(MechanismState<T>&);                       \
  extern template void momentum_matrix(MechanismState<T>&, Mat6X<T>&);            \
  extern template void centroidal_momentum_matrix(MechanismState<T>&, Mat6X<T>&); \
  extern template Force<T> momentum_rate_bias(MechanismState<T>&);                \
  extern template Force<T> centroidal_momentum_rate_bias(MechanismState<T>&);     \
  extern template T kinetic_energy(MechanismState<T>&);                           \
  extern template T gravitational_potential_energy(MechanismState<T>&);
ROBODYN_DECLARE_MOMENTUM(double)
ROBODYN_DECLARE_MOMENTUM(Dual)
#undef ROBODYN_DECLARE_MOMENTUM

}  // namespace robodyn
