#include "robodyn/dynamics/mass_matrix_impl.h"

namespace robodyn {
template void mass_matrix(MechanismState<double>&, MatX<double>&);
template void mass_matrix(MechanismState<Dual>&, MatX<Dual>&);
}  // namespace robodyn
