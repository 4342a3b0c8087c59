// PushDisturbance: a push on a robot, as a Controller<double> wrapped around the real one.
// It forwards period(), tick(), failed() and message() to the inner controller (so a digital
// controller keeps its zero-order hold and the simulator still lands on its ticks) and, at
// every dynamics evaluation with t in [start, start + duration), adds the generalized force
// Jᵀ F of a world-frame force F acting at a point of a body (J the point's Jacobian). The push
// is continuous, not held by the controller's hold: the environment pushes, not the actuators.
#pragma once

#include "robodyn/sim/controller.h"

namespace robodyn {

struct PushOptions {
  BodyId body = 1;                          ///< the body pushed
  Vec3<double> point = Vec3<double>::Zero();  ///< point of application in the body frame [m]
  Vec3<double> force = Vec3<double>::Zero();  ///< world frame [N]
  double start = 1.0;                       ///< [s]
  double duration = 0.1;                    ///< [s]
};

class PushDisturbance : public Controller<double> {
 public:
  /// `inner` may be null (only the push); it must outlive this object.
  PushDisturbance(Controller<double>* inner, const PushOptions& options);

  void compute(double t, MechanismState<double>& state, VecX<double>& tau) override;
  double period() const override { return inner_ ? inner_->period() : 0.0; }
  void tick(double t, MechanismState<double>& state) override {
    if (inner_) inner_->tick(t, state);
  }
  bool failed() const override { return inner_ && inner_->failed(); }
  const char* message() const override { return inner_ ? inner_->message() : ""; }

  bool active(double t) const { return t >= options_.start && t < options_.start + options_.duration; }
  const PushOptions& options() const { return options_; }

 private:
  Controller<double>* inner_;
  PushOptions options_;
};

/// Adds Jᵀ F to tau (nv) for the world force F at p_B on `body` (no allocation).
void add_point_force(MechanismState<double>& state, BodyId body, const Vec3<double>& p_B, const Vec3<double>& F,
                     VecX<double>& tau);

}  // namespace robodyn
