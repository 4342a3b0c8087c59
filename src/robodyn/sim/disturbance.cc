#include "robodyn/sim/disturbance.h"

#include "robodyn/common/error.h"

namespace robodyn {

PushDisturbance::PushDisturbance(Controller<double>* inner, const PushOptions& options)
    : inner_(inner), options_(options) {
  if (!(options.duration >= 0) || !options.force.allFinite())
    throw Error("push: the force must be finite and the duration ≥ 0");
}

void PushDisturbance::compute(double t, MechanismState<double>& state, VecX<double>& tau) {
  if (inner_) inner_->compute(t, state, tau);
  if (active(t)) add_point_force(state, options_.body, options_.point, options_.force, tau);
}

void add_point_force(MechanismState<double>& state, BodyId body, const Vec3<double>& p_B, const Vec3<double>& F,
                     VecX<double>& tau) {
  // Jᵀ F with J's columns S_k (world motion subspaces about the world origin) mapped to the
  // point: column k of J is v_k + ω_k × p, so (Jᵀ F)_k = v_k·F + ω_k·(p × F) — the wrench
  // [p × F; F] about the world origin dotted with S_k, along the body's path to the root.
  const Mechanism& m = state.mechanism();
  const Vec3<double> p = state.X_WB(body).transform_point(p_B);
  const Vec3<double> moment = p.cross(F);
  const Mat6X<double>& S = state.S_W();
  for (BodyId b = body; b > 0; b = m.parent_body(b)) {
    const Joint& j = m.joint(parent_joint(b));
    for (int k = 0; k < j.nv; ++k) {
      const int c = j.v_index + k;
      tau[c] += S.col(c).head<3>().dot(moment) + S.col(c).tail<3>().dot(F);
    }
  }
}

}  // namespace robodyn
