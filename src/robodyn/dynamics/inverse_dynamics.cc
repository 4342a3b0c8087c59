#include "robodyn/dynamics/inverse_dynamics_impl.h"

namespace robodyn {
#define ROBODYN_INSTANTIATE_ID(T)                                                       \
  template void inverse_dynamics(MechanismState<T>&, DynamicsResult<T>&,                \
                                 const VecX<T>&, VecX<T>&, \
                                 std::type_identity_t<ExternalWrenches<T>>);                                  \
  template void dynamics_bias(MechanismState<T>&, DynamicsResult<T>&,                   \
                              VecX<T>&, std::type_identity_t<ExternalWrenches<T>>);                \
  template void mass_matrix_and_bias(MechanismState<T>&, DynamicsResult<T>&,            \
                                     std::type_identity_t<ExternalWrenches<T>>);
ROBODYN_INSTANTIATE_ID(double)
ROBODYN_INSTANTIATE_ID(Dual)
}  // namespace robodyn
