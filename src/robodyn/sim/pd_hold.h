// Holding a pose: a joint-space PD law plus a feed-forward torque, τ = τ_ff + K_p (q* − q) −
// K_d v on every revolute/prismatic joint (floating joints are unactuated), and the pieces to
// set it up for a robot standing on soft contact:
//  - stance_feedforward_torque: the torque that holds the pose in static equilibrium. Fixed
//    base: the gravity torque g(q*). Floating base: the contact forces f (3 per point) of
//    least norm that balance the unactuated rows, S_fᵀ (g − Jᵀ f) = 0, then τ_ff = g − Jᵀ f
//    (the static part of inverse dynamics with those forces).
//  - pd_hold_gains: K_p = ω² I_j, K_d = 2 ζ ω I_j from an effective inertia I_j per joint —
//    the inertia the joint moves: its subtree's (M_jj) if no contact point hangs below it,
//    otherwise the rest of the robot's (the stance leg carries the body); then, while the
//    free-floating robot's fastest mode of M⁻¹K_d (or M⁻¹K_p) exceeds max_damping_rate (or
//    max_stiffness_rate), the gains of the joints carrying that mode are scaled by 0.8, so
//    light links (wrists, feet, the small links between Atlas's hip and back joints) keep
//    modes an explicit step of a few ms can follow.
#pragma once

#include "robodyn/contact/soft_contact.h"
#include "robodyn/sim/controller.h"

namespace robodyn {

struct PdHoldOptions {
  double frequency = 25.0;           ///< closed-loop natural frequency ω [rad/s]
  double damping_ratio = 1.0;        ///< ζ
  double max_stiffness_rate = 2e5;   ///< largest eigenvalue of M⁻¹K_p [1/s²] (450 rad/s)
  double max_damping_rate = 450.0;   ///< largest eigenvalue of M⁻¹K_d [1/s]
};

class PdHoldController : public Controller<double> {
 public:
  /// Sizes: q_nominal nq; tau_ff, kp, kd nv (entries of unactuated coordinates ignored).
  PdHoldController(const Mechanism& mechanism, VecX<double> q_nominal, VecX<double> tau_ff, VecX<double> kp,
                   VecX<double> kd);
  void compute(double t, MechanismState<double>& state, VecX<double>& tau) override;

  const VecX<double>& q_nominal() const { return q_nominal_; }
  const VecX<double>& feedforward() const { return tau_ff_; }
  const VecX<double>& kp() const { return kp_; }
  const VecX<double>& kd() const { return kd_; }

 private:
  std::vector<int> q_index_, v_index_;  // actuated one-coordinate joints
  VecX<double> q_nominal_, tau_ff_, kp_, kd_;
};

/// τ_ff (nv) holding `state`'s configuration (v is taken as 0) in static equilibrium; with a
/// floating base the contact's points carry the weight (see above). `contact` may be null.
VecX<double> stance_feedforward_torque(MechanismState<double>& state, const SoftContact* contact);

/// K_p and K_d (nv) at `state`'s configuration (see above).
void pd_hold_gains(MechanismState<double>& state, const SoftContact* contact, const PdHoldOptions& options,
                   VecX<double>& kp, VecX<double>& kd);

/// PD hold of `state`'s configuration with the stance feed-forward and pd_hold_gains.
PdHoldController make_pd_hold(MechanismState<double>& state, const SoftContact* contact,
                              const PdHoldOptions& options = {});

}  // namespace robodyn
