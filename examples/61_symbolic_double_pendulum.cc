// Symbolic dynamics (issue 8): the closed-form M(q), C(q, v) and g(q) of the planar double
// pendulum (models/double_pendulum: rods of 1 m, 1 kg and 2 kg), printed from the same
// generic CRBA and RNEA that run in double, with robodyn::Symbolic (GiNaC). URDF numbers
// become exact rationals (0.08333… → 1/12), so the expressions are exact.
#include <cstdio>
#include <iostream>

#if ROBODYN_HAVE_GINAC
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/scalars/symbolic_dynamics.h"

using namespace robodyn;

int main() {
  const Mechanism pendulum = mechanism_from_urdf("models/double_pendulum/double_pendulum.urdf");
  const GiNaC::symbol q1("q1"), q2("q2"), v1("v1"), v2("v2");
  const SymbolicDynamics d = symbolic_dynamics(pendulum, {q1, q2}, {v1, v2});
  std::cout << "Double pendulum (models/double_pendulum/double_pendulum.urdf), angles from the\n"
               "downward vertical, M(q) v' + C(q, v) v + g(q) = tau:\n\n";
  for (int i = 0; i < 2; ++i)
    for (int k = i; k < 2; ++k) std::cout << "M" << i + 1 << k + 1 << " = " << d.mass_matrix(i, k) << "\n";
  std::cout << "\n";
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 2; ++k) std::cout << "C" << i + 1 << k + 1 << " = " << d.coriolis(i, k) << "\n";
  std::cout << "\n";
  for (int i = 0; i < 2; ++i) std::cout << "g" << i + 1 << " = " << d.gravity[i] << "\n";
  std::cout << "\nbias c = C v + g (RNEA):\n";
  for (int i = 0; i < 2; ++i) std::cout << "c" << i + 1 << " = " << d.bias[i] << "\n";
  // The same expressions evaluate to the double algorithms' numbers (a spot check).
  const GiNaC::exmap at = {{q1, 0.3}, {q2, -0.4}, {v1, 1.0}, {v2, 0.5}};
  std::cout << "\nat q = (0.3, -0.4), v = (1, 0.5): M11 = " << GiNaC::evalf(d.mass_matrix(0, 0).ex().subs(at))
            << ", c1 = " << GiNaC::evalf(d.bias[0].ex().subs(at)) << "\n";
  return 0;
}
#else
int main() {
  std::printf("GiNaC (libginac-dev) was not found at configure time: symbolic dynamics disabled\n");
  return 0;
}
#endif
