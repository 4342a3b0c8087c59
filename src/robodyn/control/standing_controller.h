// A standing (balancing) controller for a humanoid on both feet, assembled from the pieces of
// this module with QPControl.jl's StandingController defaults:
//   - linear momentum rate task, weight 1: ḣ_lin,des = m c̈_des, c̈_des = PD(c_ref − c, −ċ),
//     kp 10, kd 2√10; c_ref = the nominal centre of mass + com_offset;
//   - pelvis orientation, hard: ω̇_des = PD toward the nominal orientation, kp 20, kd 2√20;
//   - each foot, hard: zero spatial acceleration relative to the world (no slip);
//   - every one-dof joint not on a pelvis-to-foot path (Atlas: back, neck, arms: 18), hard:
//     v̇_des = kp (q_ref − q) − kd v, kp 100, kd 20, q_ref the nominal configuration;
//   - joint-acceleration regularization 0.05, contact force weight 1e-3;
//   - contact points on the feet with a 4-edge friction pyramid, μ = 0.8.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "robodyn/contact/soft_contact.h"
#include "robodyn/control/momentum_based_controller.h"
#include "robodyn/control/pd.h"

namespace robodyn::control {

struct StandingControllerOptions {
  std::string pelvis = "pelvis";
  std::vector<std::string> feet = {"l_foot", "r_foot"};
  PdGains com = PdGains::critically_damped(10.0);
  Vec3<double> com_offset = Vec3<double>::Zero();  ///< c_ref − nominal CoM [m]
  double com_weight = 1.0;
  PdGains pelvis_orientation = PdGains::critically_damped(20.0);
  PdGains posture{100.0, 20.0};
  double mu = 0.8;
  double max_normal_force = 1e6;  ///< [N] per point
  double force_weight = 1e-3;
  MomentumControllerOptions momentum;
};

class StandingController : public Controller<double> {
 public:
  /// `points`: candidate contact points (e.g. SoftContact::points()); those on the feet are
  /// used. `nominal`: the pose to hold (its CoM, pelvis orientation and joint angles).
  StandingController(const Mechanism& mechanism, const std::vector<ContactPoint>& points,
                     MechanismState<double>& nominal, StandingControllerOptions options = {});

  void compute(double t, MechanismState<double>& state, VecX<double>& tau) override;
  /// MomentumBasedController::reset (the targets are the constructor's; set_com_target is not
  /// undone).
  void reset() { controller_.reset(); }

  MomentumBasedController& momentum_controller() { return controller_; }
  const MomentumBasedController& momentum_controller() const { return controller_; }
  const Vec3<double>& com_target() const { return com_target_; }
  void set_com_target(const Vec3<double>& c) { com_target_ = c; }
  /// The one-dof joints under posture control.
  const std::vector<JointId>& posture_joints() const { return posture_joints_; }
  const StandingControllerOptions& options() const { return options_; }

 private:
  StandingControllerOptions options_;
  MomentumBasedController controller_;
  BodyId pelvis_;
  Mat3<double> pelvis_target_;
  Vec3<double> com_target_;
  VecX<double> q_ref_;
  std::shared_ptr<LinearMomentumRateTask> momentum_task_;
  std::shared_ptr<AngularAccelerationTask> pelvis_task_;
  std::vector<std::shared_ptr<JointAccelerationTask>> posture_tasks_;
  std::vector<JointId> posture_joints_;
};

}  // namespace robodyn::control
