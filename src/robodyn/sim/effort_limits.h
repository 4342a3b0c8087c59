// The actuators' effort limits in the plant: whatever a controller asks for, the simulated
// joint motors apply at most |τᵢ| ≤ limitᵢ, the URDF's <limit effort> (a robot's motor
// drivers saturate the same way). A limit of 0, which URDF files often write for "not given",
// and a missing one both mean unlimited; the floating base has no actuator and no limit.
// SaturatingController wraps the controller the simulator calls and records the largest
// ratio |τᵢ|/limitᵢ actually applied (≤ 1) and asked for, and how many ticks (digital
// controllers) or evaluations (continuous ones) asked for more than a limit.
#pragma once

#include "robodyn/sim/controller.h"

namespace robodyn {

/// |effort| per v index (∞ where unlimited).
VecX<double> effort_limits(const Mechanism& mechanism);

class SaturatingController : public Controller<double> {
 public:
  /// `inner` must outlive this object.
  SaturatingController(Controller<double>& inner, const Mechanism& mechanism);

  void compute(double t, MechanismState<double>& state, VecX<double>& tau) override;
  double period() const override { return inner_->period(); }
  void tick(double t, MechanismState<double>& state) override {
    inner_->tick(t, state);
    fresh_tick_ = true;
  }
  bool failed() const override { return inner_->failed(); }
  const char* message() const override { return inner_->message(); }

  const VecX<double>& limits() const { return limits_; }
  double max_effort_ratio() const { return max_applied_; }  ///< largest |τᵢ|/limitᵢ applied
  double max_requested_effort_ratio() const { return max_requested_; }  ///< the same, asked for
  long saturated_ticks() const { return saturated_; }

 private:
  Controller<double>* inner_;
  VecX<double> limits_;
  double max_applied_ = 0.0, max_requested_ = 0.0;
  long saturated_ = 0;
  bool fresh_tick_ = false;
};

}  // namespace robodyn
