// The algorithms instantiated for robodyn::Interval (one translation unit per scalar type,
// docs/design.md#generic-scalars): kinematics, mass matrix (CRBA) and inverse dynamics / bias (RNEA).
#include "robodyn/scalars/interval_dynamics.h"

#include <vector>

#include "robodyn/common/error.h"
#include "robodyn/dynamics/dynamics_result_impl.h"
#include "robodyn/dynamics/inverse_dynamics_impl.h"
#include "robodyn/dynamics/mass_matrix_impl.h"
#include "robodyn/dynamics/mechanism_state_impl.h"
#include "robodyn/model/joint_kinematics.h"

namespace robodyn {

VecX<Interval> configuration_box(const Mechanism& mechanism, const VecX<double>& q0, double radius,
                                 double quaternion_radius) {
  if (q0.size() != mechanism.nq())
    throw Error("configuration_box: q has " + std::to_string(q0.size()) + " entries; expected nq = " +
                std::to_string(mechanism.nq()));
  VecX<Interval> q = q0.cast<Interval>();
  for (const Joint& j : mechanism.joints()) {
    Interval* qj = q.data() + j.q_index;
    switch (j.type) {
      case JointType::revolute:
      case JointType::prismatic: qj[0] = interval_around(q0[j.q_index], radius); break;
      case JointType::planar:
        for (int k = 0; k < 3; ++k) qj[k] = interval_around(q0[j.q_index + k], radius);
        break;
      case JointType::floating:
      case JointType::spherical:
        if (quaternion_radius > 0.0) {
          for (int k = 0; k < 4; ++k) qj[k] = interval_around(q0[j.q_index + k], quaternion_radius);
          normalize_configuration(j, qj);  // q / |q| on boxes: encloses every normalized point
        }
        break;
      case JointType::fixed: break;
    }
  }
  return q;
}

IntervalDynamics interval_dynamics(const Mechanism& mechanism, const VecX<Interval>& q, const VecX<double>& v,
                                   const VecX<double>& vdot) {
  MechanismState<Interval> state(mechanism);
  DynamicsResult<Interval> result(mechanism);
  state.set_q(q);
  state.set_v(v.cast<Interval>());
  IntervalDynamics out;
  out.mass_matrix.resize(mechanism.nv(), mechanism.nv());
  out.tau.resize(mechanism.nv());
  mass_matrix(state, out.mass_matrix);
  inverse_dynamics(state, result, VecX<Interval>(vdot.cast<Interval>()), out.tau);
  return out;
}

IntervalDynamics interval_dynamics_subdivided(const Mechanism& mechanism, const VecX<Interval>& q,
                                              const VecX<double>& v, const VecX<double>& vdot, int splits) {
  std::vector<int> boxed;
  for (int i = 0; i < q.size(); ++i)
    if (q[i].upper() > q[i].lower()) boxed.push_back(i);
  double count = 1.0;
  for (std::size_t i = 0; i < boxed.size(); ++i) count *= splits;
  if (splits < 1 || count > 1e6)
    throw Error("interval_dynamics_subdivided: " + std::to_string(splits) + "^" + std::to_string(boxed.size()) +
                " sub-boxes; expected splits >= 1 and at most 1e6 sub-boxes");
  // Piece k of [lo, hi]: consecutive pieces share their computed end point, the first starts
  // at lo and the last ends at hi, so the pieces cover the interval whatever the rounding.
  auto piece = [&](const Interval& x, int k) {
    const double lo = x.lower(), w = x.upper() - x.lower();
    const double a = k == 0 ? lo : lo + w * k / splits;
    const double b = k == splits - 1 ? x.upper() : lo + w * (k + 1) / splits;
    return Interval(a, b);
  };
  IntervalDynamics hull;
  std::vector<int> index(boxed.size(), 0);
  VecX<Interval> sub = q;
  for (long n = 0; n < static_cast<long>(count); ++n) {
    for (std::size_t d = 0; d < boxed.size(); ++d) sub[boxed[d]] = piece(q[boxed[d]], index[d]);
    const IntervalDynamics r = interval_dynamics(mechanism, sub, v, vdot);
    if (n == 0) {
      hull = r;
    } else {
      for (Eigen::Index i = 0; i < r.mass_matrix.size(); ++i)
        hull.mass_matrix(i) = interval_hull(hull.mass_matrix(i), r.mass_matrix(i));
      for (Eigen::Index i = 0; i < r.tau.size(); ++i) hull.tau(i) = interval_hull(hull.tau(i), r.tau(i));
    }
    for (std::size_t d = 0; d < boxed.size() && ++index[d] == splits; ++d) index[d] = 0;  // odometer
  }
  return hull;
}

template class MechanismState<Interval>;
template struct DynamicsResult<Interval>;
template void mass_matrix(MechanismState<Interval>&, MatX<Interval>&);
template void inverse_dynamics(MechanismState<Interval>&, DynamicsResult<Interval>&, const VecX<Interval>&,
                               VecX<Interval>&, std::type_identity_t<ExternalWrenches<Interval>>);
template void dynamics_bias(MechanismState<Interval>&, DynamicsResult<Interval>&, VecX<Interval>&,
                            std::type_identity_t<ExternalWrenches<Interval>>);
template void mass_matrix_and_bias(MechanismState<Interval>&, DynamicsResult<Interval>&,
                                   std::type_identity_t<ExternalWrenches<Interval>>);

}  // namespace robodyn
