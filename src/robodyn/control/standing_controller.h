// A standing (balancing) controller for a legged robot on its feet, assembled from the pieces
// of this module after QPControl.jl's StandingController, made robust to pushes (Koolen et
// al., IJHR 2016, §4–5: every motion task is weighted, so the QP is feasible whatever the
// state; only physics — Newton–Euler, friction pyramids, torque limits — is hard):
//   - each foot: zero spatial acceleration relative to the world, weight 1e5 (the contact:
//     any other task gives way first, but a foot that must tip may);
//   - linear momentum rate: ḣ_lin,des = m c̈_des from the DCM law (dcm_com_law.h; Englsberger
//     et al., T-RO 2015) toward the CoM reference (the nominal CoM + com_offset, or a sway);
//   - centroidal angular momentum rate: k̇_des = −k_k k, a light weight, so that when the
//     centre of pressure reaches a foot's edge the QP can still push the CoM by swinging the
//     upper body (the hip strategy) and then damps that swing out;
//   - pelvis orientation: ω̇_des = PD toward the nominal orientation;
//   - every one-dof joint not on a pelvis-to-foot path (Atlas: back, neck, arms: 18):
//     v̇_des = kp (q_ref − q) − kd v toward the nominal configuration;
//   - contact points on the feet with a 4-edge friction pyramid inscribed in the simulator's
//     cone (μ from the contact model): ρ ≥ 0 at each point keeps each foot's centre of
//     pressure inside the convex hull of its points, its support polygon.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "robodyn/contact/soft_contact.h"
#include "robodyn/control/com_sway.h"
#include "robodyn/control/dcm_com_law.h"
#include "robodyn/control/momentum_based_controller.h"
#include "robodyn/control/pd.h"

namespace robodyn::control {

struct StandingControllerOptions {
  std::string pelvis = "pelvis";
  std::vector<std::string> feet = {"l_foot", "r_foot"};
  DcmGains com;                                    ///< ω₀ is set from the nominal CoM height
  /// > 0: k_ξ = com_stiffness / ω₀, i.e. the CoM error's stiffness k_ξ ω₀ [1/s²] is given
  /// (the batch runner's com_kp) rather than the DCM gain.
  double com_stiffness = 0.0;
  Vec3<double> com_offset = Vec3<double>::Zero();  ///< c_ref − nominal CoM [m]
  ComSway sway;                                    ///< a moving CoM reference (off by default)
  /// Weights, each per squared unit of its task: (m/s²)² for the CoM acceleration ḣ/m,
  /// (N m)² for k̇, (rad/s²)² and (m/s²)² for the others.
  double foot_weight = 1e5;
  /// A contact point counts as touching while it is at most this far above the ground
  /// height of the nominal stance [m]; a point above it carries no force in the plan (a
  /// lifted heel, a foot off the ground). Off (∞) by default: on Atlas's soft ground it
  /// lowered the push ladder (a rocking foot loses its points' support in the plan sooner
  /// than the ground lets go of it).
  double contact_activation_height = std::numeric_limits<double>::infinity();
  double com_weight = 1e3;
  double angular_momentum_weight = 1e-3;
  double pelvis_weight = 10.0;
  double posture_weight = 1.0;
  double angular_momentum_damping = 2.0;  ///< k_k [1/s]
  /// The feet's desired spatial acceleration is −foot_damping · V_foot: a foot that slips or
  /// rocks is brought back to rest instead of being left to drift [1/s].
  double foot_damping = 20.0;
  PdGains pelvis_orientation = PdGains::critically_damped(20.0);
  PdGains posture{100.0, 20.0};
  double mu = 0.8;                 ///< the friction coefficient of the ground contact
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
  /// The constant CoM target (the sway, if any, moves about it).
  const Vec3<double>& com_target() const { return com_target_; }
  void set_com_target(const Vec3<double>& c) { com_target_ = c; }
  /// The CoM reference at time t (the target plus the sway).
  ComReference com_reference(double t) const { return com_sway_reference(options_.sway, com_target_, t); }
  /// The one-dof joints under posture control.
  const std::vector<JointId>& posture_joints() const { return posture_joints_; }
  const StandingControllerOptions& options() const { return options_; }

 private:
  void add_contacts(const Mechanism& m, const std::vector<ContactPoint>& points, const std::vector<BodyId>& feet);

  StandingControllerOptions options_;
  MomentumBasedController controller_;
  BodyId pelvis_;
  Mat3<double> pelvis_target_;
  Vec3<double> com_target_;
  VecX<double> q_ref_;
  std::shared_ptr<LinearMomentumRateTask> momentum_task_;
  std::shared_ptr<AngularMomentumRateTask> angular_task_;
  std::shared_ptr<AngularAccelerationTask> pelvis_task_;
  std::vector<std::shared_ptr<SpatialAccelerationTask>> foot_tasks_;
  std::vector<BodyId> feet_;
  double ground_height_ = 0.0;  // the lowest foot point of the nominal stance [m]
  std::vector<std::shared_ptr<JointAccelerationTask>> posture_tasks_;
  std::vector<JointId> posture_joints_;
};

}  // namespace robodyn::control
