// The algorithms instantiated for robodyn::IntervalTangent (derivative enclosures over boxes)
// and the centered form of interval_dynamics built on them.
#include "robodyn/scalars/interval_tangent.h"

#include <vector>

#include "robodyn/common/error.h"
#include "robodyn/dynamics/dynamics_result_impl.h"
#include "robodyn/dynamics/inverse_dynamics_impl.h"
#include "robodyn/dynamics/mass_matrix_impl.h"
#include "robodyn/dynamics/mechanism_state_impl.h"
#include "robodyn/scalars/interval_dynamics.h"

namespace robodyn {

using IT = IntervalTangent;
template class MechanismState<IT>;
template struct DynamicsResult<IT>;
template void mass_matrix(MechanismState<IT>&, MatX<IT>&);
template void inverse_dynamics(MechanismState<IT>&, DynamicsResult<IT>&, const VecX<IT>&, VecX<IT>&,
                               std::type_identity_t<ExternalWrenches<IT>>);

IntervalDynamics interval_dynamics_centered(const Mechanism& mechanism, const VecX<Interval>& q,
                                            const VecX<double>& v, const VecX<double>& vdot) {
  const int nv = mechanism.nv();
  VecX<double> qc(q.size());
  for (int i = 0; i < q.size(); ++i) qc[i] = boost::numeric::median(q[i]);  // inside the box
  IntervalDynamics out = interval_dynamics(mechanism, qc.cast<Interval>(), v, vdot);  // f(q_c), rigorous
  MechanismState<IT> state(mechanism);
  DynamicsResult<IT> result(mechanism);
  VecX<IT> qt(q.size()), vdot_t = vdot.cast<IT>(), tau(nv);
  MatX<IT> M(nv, nv);
  for (int k = 0; k < q.size(); ++k) {
    if (!(q[k].upper() > q[k].lower())) continue;
    for (int i = 0; i < q.size(); ++i) qt[i] = IT(q[i], Interval(i == k ? 1.0 : 0.0));
    state.set_q(qt);
    state.set_v(v.cast<IT>());
    mass_matrix(state, M);
    inverse_dynamics(state, result, vdot_t, tau);
    const Interval dq = Interval(q[k] - Interval(qc[k]));
    for (Eigen::Index i = 0; i < M.size(); ++i) out.mass_matrix(i) += Interval(M(i).d * dq);
    for (int i = 0; i < nv; ++i) out.tau[i] += Interval(tau[i].d * dq);
  }
  // Both are enclosures: keep their intersection.
  const IntervalDynamics natural = interval_dynamics(mechanism, q, v, vdot);
  for (Eigen::Index i = 0; i < out.mass_matrix.size(); ++i)
    out.mass_matrix(i) = boost::numeric::intersect(static_cast<const BoostInterval&>(out.mass_matrix(i)),
                                                   static_cast<const BoostInterval&>(natural.mass_matrix(i)));
  for (int i = 0; i < nv; ++i)
    out.tau[i] = boost::numeric::intersect(static_cast<const BoostInterval&>(out.tau[i]),
                                           static_cast<const BoostInterval&>(natural.tau[i]));
  return out;
}

}  // namespace robodyn
