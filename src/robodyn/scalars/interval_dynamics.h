// The dynamics algorithms available for robodyn::Interval (instantiated in interval.cc):
// MechanismState<Interval>, DynamicsResult<Interval>, mass_matrix, inverse_dynamics,
// dynamics_bias, mass_matrix_and_bias. Helpers to build boxes around double vectors and to
// measure them.
#pragma once

#include "robodyn/dynamics/dynamics_result.h"
#include "robodyn/dynamics/inverse_dynamics.h"
#include "robodyn/dynamics/mass_matrix.h"
#include "robodyn/dynamics/mechanism_state.h"
#include "robodyn/scalars/interval.h"

namespace robodyn {

/// Degenerate intervals [x, x].
template <typename Derived>
MatX<Interval> to_interval(const Eigen::MatrixBase<Derived>& x) {
  return x.template cast<Interval>();
}
/// Largest width over the entries.
template <typename Derived>
double max_width(const Eigen::MatrixBase<Derived>& x) {
  double w = 0.0;
  for (Eigen::Index j = 0; j < x.cols(); ++j)
    for (Eigen::Index i = 0; i < x.rows(); ++i) w = std::max(w, boost::numeric::width(x(i, j)));
  return w;
}

/// q0 with every revolute, prismatic and planar coordinate widened to [q0 − radius, q0 + radius],
/// and the quaternion of every floating and spherical joint widened by ±quaternion_radius per
/// component and then normalized in interval arithmetic: an enclosure of every normalized
/// quaternion of that box. Positions of floating joints stay points.
VecX<Interval> configuration_box(const Mechanism& mechanism, const VecX<double>& q0, double radius,
                                 double quaternion_radius = 0.0);

/// Mass matrix and inverse dynamics τ(q, v, v̇) enclosing every q of the box (v, v̇ points).
struct IntervalDynamics {
  MatX<Interval> mass_matrix;
  VecX<Interval> tau;
};
IntervalDynamics interval_dynamics(const Mechanism& mechanism, const VecX<Interval>& q, const VecX<double>& v,
                                   const VecX<double>& vdot);
/// The same enclosure by the centered (mean-value) form with derivative enclosures over the
/// box (interval_tangent.h; one extra sweep per boxed coordinate), intersected with the
/// natural one: much tighter for small boxes (excess O(r²) instead of O(r)).
IntervalDynamics interval_dynamics_centered(const Mechanism& mechanism, const VecX<Interval>& q,
                                            const VecX<double>& v, const VecX<double>& vdot);

/// The hull of interval_dynamics over a grid of `splits` sub-boxes per non-degenerate
/// coordinate of q (splits^n evaluations; robodyn::Error beyond 10⁶): the over-estimate of the
/// natural interval extension shrinks roughly in proportion to the sub-box width.
IntervalDynamics interval_dynamics_subdivided(const Mechanism& mechanism, const VecX<Interval>& q,
                                              const VecX<double>& v, const VecX<double>& vdot, int splits);

extern template class MechanismState<Interval>;
extern template struct DynamicsResult<Interval>;

}  // namespace robodyn
