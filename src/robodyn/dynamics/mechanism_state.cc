#include "robodyn/dynamics/mechanism_state_impl.h"

namespace robodyn {
template class MechanismState<double>;
template class MechanismState<Dual>;
}  // namespace robodyn
