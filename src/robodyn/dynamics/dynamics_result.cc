#include "robodyn/dynamics/dynamics_result_impl.h"

namespace robodyn {

template struct DynamicsResult<double>;
template struct DynamicsResult<Dual>;

}  // namespace robodyn
