// Instantiations of MechanismOde (mechanism_ode_impl.h) for double and Dual.
#include "robodyn/sim/mechanism_ode_impl.h"

namespace robodyn {

template class MechanismOde<double>;
template class MechanismOde<Dual>;
template void configuration_derivative(const Mechanism&, const VecX<double>&, const VecX<double>&, VecX<double>&);
template void configuration_derivative(const Mechanism&, const VecX<Dual>&, const VecX<Dual>&, VecX<Dual>&);

}  // namespace robodyn
