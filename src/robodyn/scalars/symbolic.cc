// robodyn::Symbolic's out-of-line parts and the algorithms instantiated for it (one
// translation unit per scalar type, docs/design.md#generic-scalars): kinematics, mass matrix and inverse
// dynamics / bias.
#include "robodyn/scalars/symbolic_dynamics.h"

#include <cmath>
#include <cstdint>
#include <sstream>

#include "robodyn/common/error.h"
#include "robodyn/dynamics/dynamics_result_impl.h"
#include "robodyn/dynamics/inverse_dynamics_impl.h"
#include "robodyn/dynamics/mass_matrix_impl.h"
#include "robodyn/dynamics/mechanism_state_impl.h"

namespace robodyn {

GiNaC::ex Symbolic::exact_number(double d) {
  if (!std::isfinite(d)) throw Error("Symbolic: cannot represent the non-finite constant " + std::to_string(d));
  if (d == std::floor(d) && std::abs(d) < 9.0e15) return GiNaC::numeric(static_cast<long>(d));
  // Continued-fraction convergents p/q of |d|: the first one that rounds back to d.
  const double a = std::abs(d);
  long p0 = 1, q0 = 0, p1 = static_cast<long>(std::floor(a)), q1 = 1;
  double x = a - std::floor(a);
  for (int it = 0; it < 40 && x > 0.0 && q1 <= 1000000; ++it) {
    if (static_cast<double>(p1) / static_cast<double>(q1) == a) break;
    x = 1.0 / x;
    const double f = std::floor(x);
    if (f > 1e9) break;
    const long ai = static_cast<long>(f);
    const long p2 = ai * p1 + p0, q2 = ai * q1 + q0;
    p0 = p1; q0 = q1; p1 = p2; q1 = q2;
    x -= f;
  }
  const double sign = d < 0 ? -1.0 : 1.0;
  if (q1 <= 1000000 && static_cast<double>(p1) / static_cast<double>(q1) == a)
    return GiNaC::numeric(static_cast<long>(sign) * p1, q1);
  // Otherwise the exact binary value m · 2^e.
  int e = 0;
  const double m = std::frexp(d, &e);
  const auto mi = static_cast<std::int64_t>(std::ldexp(m, 53));
  return GiNaC::numeric(static_cast<long>(mi)) * GiNaC::pow(GiNaC::numeric(2), e - 53);
}

int symbolic_compare(const Symbolic& a, const Symbolic& b, const char* op) {
  const GiNaC::ex diff = (a.ex() - b.ex()).evalf();
  if (GiNaC::is_a<GiNaC::numeric>(diff)) {
    const GiNaC::numeric n = GiNaC::ex_to<GiNaC::numeric>(diff);
    if (n.is_real()) return n.is_zero() ? 0 : (n.is_positive() ? 1 : -1);
  }
  std::ostringstream what;
  what << "Symbolic: cannot decide the branch (" << a.ex() << ") " << op << " (" << b.ex()
       << ") for symbolic values; this code path is not branch-free";
  throw Error(what.str());
}

GiNaC::ex simplify_trig(const GiNaC::ex& e) {
  using namespace GiNaC;
  const ex rule = pow(sin(wild(0)), 2) == 1 - pow(cos(wild(0)), 2);
  ex r = e.expand();
  for (int it = 0; it < 8; ++it) {
    const ex next = r.subs(rule, subs_options::algebraic).expand();
    if (next.is_equal(r)) break;
    r = next;
  }
  return r.normal();
}

SymbolicDynamics symbolic_dynamics(const Mechanism& mechanism, const std::vector<GiNaC::symbol>& q,
                                   const std::vector<GiNaC::symbol>& v) {
  const int n = mechanism.nv();
  for (const Joint& j : mechanism.joints())
    if (j.type != JointType::fixed && j.type != JointType::revolute && j.type != JointType::prismatic)
      throw Error("symbolic_dynamics: joint '" + j.name + "' has several coordinates; expected revolute or prismatic joints");
  if (mechanism.nq() != n || static_cast<int>(q.size()) != n || static_cast<int>(v.size()) != n)
    throw Error("symbolic_dynamics: expected " + std::to_string(n) + " symbols for q and for v");
  MechanismState<Symbolic> state(mechanism);
  DynamicsResult<Symbolic> result(mechanism);
  VecX<Symbolic> qs(n), vs(n), zero = VecX<Symbolic>::Zero(n);
  for (int i = 0; i < n; ++i) { qs[i] = Symbolic(GiNaC::ex(q[i])); vs[i] = Symbolic(GiNaC::ex(v[i])); }
  SymbolicDynamics out;
  out.mass_matrix.resize(n, n);
  out.coriolis.resize(n, n);
  out.gravity.resize(n);
  out.bias.resize(n);
  state.set_q(qs);
  state.set_v(zero);
  mass_matrix(state, out.mass_matrix);
  dynamics_bias(state, result, out.gravity);
  state.set_v(vs);
  dynamics_bias(state, result, out.bias);
  auto simplify = [](Symbolic& x) { x = Symbolic(simplify_trig(x.ex())); };
  for (int i = 0; i < n; ++i) {
    simplify(out.gravity[i]);
    simplify(out.bias[i]);
    for (int k = 0; k < n; ++k) simplify(out.mass_matrix(i, k));
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      GiNaC::ex c = 0;
      for (int k = 0; k < n; ++k)
        c += (out.mass_matrix(i, j).ex().diff(q[k]) + out.mass_matrix(i, k).ex().diff(q[j]) -
              out.mass_matrix(j, k).ex().diff(q[i])) * v[k] / 2;
      out.coriolis(i, j) = Symbolic(simplify_trig(c));
    }
  return out;
}

using S = Symbolic;
template class MechanismState<S>;
template struct DynamicsResult<S>;
template void mass_matrix(MechanismState<S>&, MatX<S>&);
template void inverse_dynamics(MechanismState<S>&, DynamicsResult<S>&, const VecX<S>&, VecX<S>&,
                               std::type_identity_t<ExternalWrenches<S>>);
template void dynamics_bias(MechanismState<S>&, DynamicsResult<S>&, VecX<S>&, std::type_identity_t<ExternalWrenches<S>>);
template void mass_matrix_and_bias(MechanismState<S>&, DynamicsResult<S>&, std::type_identity_t<ExternalWrenches<S>>);

}  // namespace robodyn
