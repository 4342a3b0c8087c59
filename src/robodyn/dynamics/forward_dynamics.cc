#include "robodyn/dynamics/articulated_body_impl.h"
#include "robodyn/dynamics/forward_dynamics_cholesky_impl.h"

namespace robodyn {
#define ROBODYN_INSTANTIATE_FD(T)                                                   \
  template void forward_dynamics_cholesky(MechanismState<T>&, DynamicsResult<T>&,   \
                                          const VecX<T>&, std::type_identity_t<ExternalWrenches<T>>);     \
  template void forward_dynamics_aba(MechanismState<T>&, DynamicsResult<T>&,        \
                                     const VecX<T>&, std::type_identity_t<ExternalWrenches<T>>);
ROBODYN_INSTANTIATE_FD(double)
ROBODYN_INSTANTIATE_FD(Dual)
}  // namespace robodyn
