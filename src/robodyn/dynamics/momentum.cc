#include "robodyn/dynamics/momentum_impl.h"

namespace robodyn {
#define ROBODYN_INSTANTIATE_MOMENTUM(T)                                   \
  template Vec3<T> center_of_mass(MechanismState<T>&);                     \
  template Vec3<T> center_of_mass_velocity(MechanismState<T>&);            \
  template Momentum<T> momentum(MechanismState<T>&);                       \
  template void momentum_matrix(MechanismState<T>&, Mat6X<T>&);            \
  template void centroidal_momentum_matrix(MechanismState<T>&, Mat6X<T>&); \
  template Force<T> momentum_rate_bias(MechanismState<T>&);                \
  template Force<T> centroidal_momentum_rate_bias(MechanismState<T>&);     \
  template T kinetic_energy(MechanismState<T>&);                           \
  template T gravitational_potential_energy(MechanismState<T>&);
ROBODYN_INSTANTIATE_MOMENTUM(double)
ROBODYN_INSTANTIATE_MOMENTUM(Dual)
}  // namespace robodyn
