// robodyn::Measurement's out-of-line parts and the dynamics instantiated for it: kinematics,
// mass matrix and inverse dynamics (the simulation parts are in measurement_simulation.cc,
// so that neither translation unit takes long to compile, docs/design.md#generic-scalars).
#include "robodyn/scalars/measurement_dynamics.h"

#include <algorithm>
#include <atomic>

#include "robodyn/common/error.h"
#include "robodyn/dynamics/dynamics_result_impl.h"
#include "robodyn/dynamics/inverse_dynamics_impl.h"
#include "robodyn/dynamics/mass_matrix_impl.h"
#include "robodyn/dynamics/mechanism_state_impl.h"

namespace robodyn {

Measurement Measurement::input(double value, double sigma) {
  static std::atomic<std::uint32_t> next_id{1};
  if (!(sigma >= 0.0) || !std::isfinite(value))
    throw Error("Measurement::input: expected a finite value and sigma >= 0 (got " + std::to_string(value) +
                " ± " + std::to_string(sigma) + ")");
  Measurement m(value);
  m.n_ = 1;
  m.p_[0] = Partial{next_id.fetch_add(1), sigma, 1.0};
  return m;
}

double Measurement::uncertainty() const {
  double s2 = 0.0;
  for (int k = 0; k < n_; ++k) s2 += (p_[k].d * p_[k].sigma) * (p_[k].d * p_[k].sigma);
  return std::sqrt(s2);
}

double Measurement::derivative(const Measurement& input) const {
  if (input.n_ != 1) throw Error("Measurement::derivative: the argument is not an independent input");
  for (int k = 0; k < n_; ++k)
    if (p_[k].id == input.p_[0].id) return p_[k].d / input.p_[0].d;
  return 0.0;
}

double Measurement::covariance(const Measurement& o) const {
  double c = 0.0;
  for (int i = 0, j = 0; i < n_ && j < o.n_;) {
    if (p_[i].id < o.p_[j].id) ++i;
    else if (p_[i].id > o.p_[j].id) ++j;
    else { c += p_[i].d * o.p_[j].d * p_[i].sigma * p_[i].sigma; ++i; ++j; }
  }
  return c;
}

Measurement& Measurement::combine(double a, const Measurement& o, double b, double value) {
  // Merge two id-sorted lists; the result is written into a copy (o may alias this).
  std::array<Partial, kMaxInputs> out;
  int n = 0, i = 0, j = 0;
  auto push = [&](const Partial& p) {
    if (n == kMaxInputs)
      throw Error("Measurement: more than " + std::to_string(kMaxInputs) + " independent inputs in one value");
    out[n++] = p;
  };
  while (i < n_ || j < o.n_) {
    if (j == o.n_ || (i < n_ && p_[i].id < o.p_[j].id)) {
      push({p_[i].id, p_[i].sigma, a * p_[i].d});
      ++i;
    } else if (i == n_ || o.p_[j].id < p_[i].id) {
      push({o.p_[j].id, o.p_[j].sigma, b * o.p_[j].d});
      ++j;
    } else {
      push({p_[i].id, p_[i].sigma, a * p_[i].d + b * o.p_[j].d});
      ++i;
      ++j;
    }
  }
  std::copy_n(out.begin(), n, p_.begin());
  n_ = n;
  v_ = value;
  return *this;
}

std::ostream& operator<<(std::ostream& os, const Measurement& a) {
  return os << a.value() << " ± " << a.uncertainty();
}

using M = Measurement;
template class MechanismState<M>;
template struct DynamicsResult<M>;
template void mass_matrix(MechanismState<M>&, MatX<M>&);
template void inverse_dynamics(MechanismState<M>&, DynamicsResult<M>&, const VecX<M>&, VecX<M>&,
                               std::type_identity_t<ExternalWrenches<M>>);
template void dynamics_bias(MechanismState<M>&, DynamicsResult<M>&, VecX<M>&, std::type_identity_t<ExternalWrenches<M>>);

}  // namespace robodyn
