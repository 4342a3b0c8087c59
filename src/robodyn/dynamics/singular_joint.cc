// Errors naming the joint of a singular model (see singular_joint.h).
#include "robodyn/dynamics/singular_joint.h"

#include "robodyn/common/error.h"

namespace robodyn {

void throw_singular_joint(const Mechanism& m, BodyId body, const char* algorithm) {
  throw SingularJointError(std::string(algorithm) + ": joint '" + m.joint(m.body(body).joint).name + "' (moving body '" +
              m.body(body).name +
              "') sees a singular articulated inertia (no mass or inertia beyond it, or an invalid one); "
              "expected mass beyond every moving joint");
}

void throw_singular_coordinate(const Mechanism& m, int dof, const char* algorithm) {
  throw_singular_joint(m, m.dof_body()[static_cast<std::size_t>(dof)], algorithm);
}

}  // namespace robodyn
