#include "robodyn/dynamics/inverse_dynamics_derivatives_impl.h"

namespace robodyn {

template struct InverseDynamicsDerivatives<double>;
template void inverse_dynamics_derivatives(MechanismState<double>&, const VecX<double>&,
                                           InverseDynamicsDerivatives<double>&,
                                           std::type_identity_t<ExternalWrenches<double>>);

}  // namespace robodyn
