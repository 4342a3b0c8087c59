#include "robodyn/sim/effort_limits.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace robodyn {

VecX<double> effort_limits(const Mechanism& mechanism) {
  VecX<double> limits =
      VecX<double>::Constant(mechanism.nv(), std::numeric_limits<double>::infinity());
  for (const Joint& j : mechanism.joints()) {
    if (j.type == JointType::floating) continue;
    for (int k = 0; k < j.nv && k < static_cast<int>(j.limits.effort.size()); ++k) {
      const double e = std::abs(j.limits.effort[k]);
      if (e > 0 && std::isfinite(e)) limits[j.v_index + k] = e;
    }
  }
  return limits;
}

SaturatingController::SaturatingController(Controller<double>& inner, const Mechanism& mechanism)
    : inner_(&inner), limits_(effort_limits(mechanism)) {}

void SaturatingController::compute(double t, MechanismState<double>& state, VecX<double>& tau) {
  inner_->compute(t, state, tau);
  double requested = 0.0;
  for (int i = 0; i < static_cast<int>(tau.size()); ++i) {
    // A non-finite request is not saturated to a limit but left for the plant to reject
    // (mechanism_ode_impl.h): clamping inf would hide a broken gain, and NaN has no sign.
    if (!std::isfinite(limits_[i]) || !std::isfinite(tau[i])) continue;
    requested = std::max(requested, std::abs(tau[i]) / limits_[i]);
    tau[i] = std::clamp(tau[i], -limits_[i], limits_[i]);
    max_applied_ = std::max(max_applied_, std::abs(tau[i]) / limits_[i]);
  }
  max_requested_ = std::max(max_requested_, requested);
  const bool counts = inner_->period() > 0 ? fresh_tick_ : true;
  if (counts && requested > 1.0) ++saturated_;
  fresh_tick_ = false;
}

}  // namespace robodyn
