// A momentum-based whole-body controller for floating-base robots in contact (after
// QPControl.jl's MomentumBasedController; Koolen et al., "Design of a momentum-based control
// framework and application to the humanoid robot Atlas", IJHR 2016).
//
// Each control step solves one QP in x = [v̇ (nv); ρ (4 per contact point)]:
//   minimize    Σ_weighted w_k ‖J_k v̇ + b_k‖² + Σ_j r_j v̇_j² + Σ_i w_i ‖B ρ_i‖² + ε‖ρ‖²
//   subject to  A v̇ + Ȧv = Σ_i G_i ρ_i + W_g            (Newton–Euler of the whole robot:
//                                                       momentum rate = external wrenches)
//               J_k v̇ + b_k = 0                        (hard tasks)
//               0 ≤ ρ_i ≤ ρ_max,i                       (friction pyramid; 0 when inactive)
//               τ_min ≤ M_a v̇ + c_a − (Σ J_bᵀ G_i ρ_i)_a ≤ τ_max   (URDF effort limits)
// with G_i = [p_i × R_i B; R_i B] the world wrench (about the origin) of contact i per unit
// multiplier and W_g = [c × m g; m g]. The torques then come from inverse dynamics with the
// QP's contact wrenches, τ = M v̇* + c − Σ J_bᵀ w_b, the floating joint's entries set to 0.
//
// The QP is built once (finalize(), or the first compute()); a step only refreshes the
// parameters and warm-starts the solver: no heap allocation per step.
//
// Fallback. With weighted motion tasks the QP is feasible in every state (zero contact force
// and zero torque is the free fall, which satisfies every hard row), so the fallback is for a
// non-finite state or a numerical failure only. It does not replay an old torque: a torque
// computed for another state can feed energy into the plant. It applies the bounded damping
//     τ_a = clamp(−(M v)_a / T, ±effort)
// on the actuated joints: in joint space it decays the velocities at the rate 1/T whatever a
// link's inertia (a constant gain −d v on a light wrist is a pole far beyond what the
// integrator's step can follow), and it can never exceed the actuators' limits. A non-finite
// state gets τ = 0. Each such step is counted (fallbacks()) and outcome() says damped_hold.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "robodyn/control/contact_support.h"
#include "robodyn/control/motion_tasks.h"
#include "robodyn/dynamics/dynamics_result.h"
#include "robodyn/qp/problem.h"
#include "robodyn/sim/controller.h"

namespace robodyn::control {

struct MomentumControllerOptions {
  int basis_vectors = 4;               ///< friction-pyramid edges per contact point
  double joint_regularization = 0.05;  ///< r_j on every v̇ (QPControl's default)
  double multiplier_regularization = 1e-8;  ///< ε: the 3 × 4 basis leaves ‖Bρ‖² singular
  bool torque_limits = true;           ///< add the URDF effort limits as QP rows
  double fallback_time_constant = 0.1;  ///< T of the damped fallback [s]
  qp::ProblemOptions qp;               ///< presolve and solver settings
};

/// What the last compute() did.
enum class ControlOutcome { not_run, solved, damped_hold };
const char* control_outcome_name(ControlOutcome outcome);

class MomentumBasedController : public Controller<double> {
 public:
  explicit MomentumBasedController(const Mechanism& mechanism, MomentumControllerOptions options = {});
  ~MomentumBasedController() override;

  // ---- set-up (before finalize) ----
  /// Adds a contact point; returns its index.
  int add_contact(const ContactSupport& contact);
  /// Adds a task; weight < 0 (the default) makes it hard (an equality constraint).
  void add_task(std::shared_ptr<MotionTask> task, double weight = -1.0);
  /// r_j for the coordinates of one joint (overrides joint_regularization).
  void set_joint_regularization(JointId joint, double weight);
  /// Builds the QP. Called by the first compute() if not called before.
  void finalize();

  // ---- between steps (no allocation) ----
  ContactSupport& contact(int i) { return contacts_.at(i); }
  int num_contacts() const { return static_cast<int>(contacts_.size()); }

  /// One control step: τ (nv) for the state. Never throws after finalize(); never NaN.
  void compute(double t, MechanismState<double>& state, VecX<double>& tau) override;
  /// Forgets everything earlier steps left behind (the solver's warm start, the counters), so the next run computes exactly what a new controller would: a batch
  /// worker reuses one controller for many runs. No allocation.
  void reset();

  // ---- results of the last step ----
  ControlOutcome outcome() const { return outcome_; }
  qp::QpStatus qp_status() const { return problem_ ? problem_->status() : qp::QpStatus::kNotSolved; }
  std::string_view qp_message() const { return problem_ ? problem_->message() : std::string_view(); }
  int qp_iterations() const { return problem_ ? problem_->iterations() : 0; }
  const VecX<double>& joint_accelerations() const { return vdot_; }  ///< v̇* (last solved)
  Vec3<double> contact_force(int i) const;   ///< world force of contact i [N] (last solved)
  const Force<double>& body_wrench(BodyId b) const { return wrenches_[b]; }  ///< world, origin
  long steps() const { return steps_; }
  long fallbacks() const { return fallbacks_; }
  /// Steps whose solved τ exceeded an effort limit by more than 1e-6 N m (with limits off).
  long limit_violations() const { return limit_violations_; }
  const qp::Problem& problem() const { return *problem_; }
  const ControlContext& context() const { return context_; }
  const Mechanism& mechanism() const { return *mechanism_; }

 private:
  struct TaskEntry {
    std::shared_ptr<MotionTask> task;
    double weight;
  };
  void update_parameters(MechanismState<double>& state);
  bool solve_and_compute_torque(MechanismState<double>& state, VecX<double>& tau);
  void fallback(MechanismState<double>& state, VecX<double>& tau);

  const Mechanism* mechanism_;
  MomentumControllerOptions options_;
  std::vector<ContactSupport> contacts_;
  std::vector<TaskEntry> tasks_;
  VecX<double> regularization_;
  bool floating_ = false;
  std::vector<int> actuated_;  // v indices that carry a torque (not the floating joint's)

  // Per-step data (sized in finalize).
  ControlContext context_;
  DynamicsResult<double> dynamics_;
  Eigen::Matrix<double, 3, Eigen::Dynamic> basis_B_;  // R_BC B per contact, body frame (3 × N·P)
  std::vector<BodyId> contact_bodies_;              // distinct bodies carrying contacts
  std::vector<int> contact_body_slot_;              // per contact: index into contact_bodies_
  std::vector<Mat6X<double>> body_jacobians_;       // per contact body, world
  Mat6X<double> G_;                                 // 6 × (N · contacts)
  Eigen::Matrix<double, 6, 1> balance_rhs_;
  MatX<double> JtG_;                                // nv × (N · contacts)
  VecX<double> rho_max_;
  MatX<double> torque_rows_M_, torque_rows_JtG_;
  VecX<double> torque_lower_, torque_upper_;        // limits minus bias, per limited row
  std::vector<int> limited_;                        // v indices with finite effort limits
  VecX<double> effort_;                             // |limit| per v (inf where none)
  VecX<double> vdot_, rho_;
  std::vector<Force<double>> wrenches_;             // per body, world
  std::unique_ptr<qp::Problem> problem_;
  std::optional<qp::Variable> vdot_var_, rho_var_;

  ControlOutcome outcome_ = ControlOutcome::not_run;
  long steps_ = 0, fallbacks_ = 0, limit_violations_ = 0;
};

}  // namespace robodyn::control
