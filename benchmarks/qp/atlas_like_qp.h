// An Atlas-shaped balancing QP for benchmarks and tests: the condensed form of QPControl.jl's
// standing controller (tkoolen/QPControl.jl, src/highlevel/standing.jl; docs/control.md),
// built from a seeded synthetic humanoid that sways, advanced in 2 ms steps.
//
// Variables x = [v̇ (36: pelvis angular, pelvis linear, 12 leg and 18 upper-body joints);
// ρ (48: 12 foot contact points × 4 friction-pyramid basis multipliers)].
// Equalities (39): centroidal dynamics A_G v̇ + Ȧv = Σ w_i + w_gravity (6), zero foot
// spatial acceleration J_feet v̇ + J̇v = 0 (12), pelvis angular acceleration (3) and
// upper-body joint accelerations (18) at their PD targets — these 21 fix one variable each.
// Bounds (48): 0 ≤ ρ ≤ ρ_max. Objective: ‖A_lin v̇ + Ȧ_lin v − ḣ_des‖² + 0.05‖v̇‖²
// + 1e-3 Σ‖B ρ_i‖² + 1e-8‖ρ‖².
//
// The mass matrix is Σ_k J_kᵀ I_k J_k over 31 bodies (SPD, ~150 kg), the centroidal rows
// are its floating-base rows moved to the centre of mass, and the contact Jacobian rows
// come from the leg chains; the body positions sway by a few cm, so every matrix changes a
// little at each step and the set of unloaded contact directions changes over time.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "robodyn/qp/problem.h"

namespace robodyn::qp::bench {

class AtlasLikeModel {
 public:
  static constexpr int kNv = 36, kContacts = 12, kBasis = 4, kNrho = kContacts * kBasis;
  static constexpr double kDt = 0.002;  // s, control period

  explicit AtlasLikeModel(unsigned seed = 1);
  /// Advances the time by kDt and recomputes every matrix below.
  void step();
  double time() const { return time_; }

  Eigen::MatrixXd mass_matrix;         // M (36×36), kg, kg·m, kg·m²
  Eigen::MatrixXd centroidal;          // A_G (6×36): centroidal momentum matrix [angular; linear]
  Eigen::VectorXd centroidal_bias;     // Ȧ_G v (6)
  Eigen::MatrixXd contact_wrench;      // W (6×48): wrench about the CoM per unit ρ
  Eigen::VectorXd gravity_wrench;      // [0; m g] about the CoM (6), N
  Eigen::MatrixXd foot_jacobian;       // J_feet (12×36), [angular; linear] per foot, world frame
  Eigen::VectorXd foot_bias;           // J̇_feet v (12)
  Eigen::VectorXd pelvis_accel_des;    // desired pelvis angular acceleration (3), rad/s²
  Eigen::VectorXd joint_accel_des;     // desired upper-body joint accelerations (18), rad/s²
  Eigen::VectorXd momentum_target;     // ḣ_des,lin − Ȧ_lin v (3), N
  Eigen::MatrixXd friction_basis;      // B (3×4): friction-pyramid edges, μ = 0.8
  double rho_max = 0;                  // upper bound of each ρ
  double total_mass = 0;               // kg

 private:
  struct Body {
    double mass;
    Eigen::Vector3d inertia;       // principal rotational inertia, kg·m²
    Eigen::Vector3d position;      // nominal CoM position (world), m
    std::vector<int> joints;       // supporting joints (indices into joints_)
  };
  struct Joint {
    Eigen::Vector3d axis;      // unit axis (world)
    Eigen::Vector3d position;  // nominal point on the axis (world), m
  };
  Eigen::Vector3d sway(const Eigen::Vector3d& nominal) const;
  void body_jacobian(const Body& body, Eigen::Matrix<double, 6, Eigen::Dynamic>& jacobian) const;

  double time_ = 0;
  std::vector<Body> bodies_;
  std::vector<Joint> joints_;  // 30 joints; joint j is velocity 6 + j
  std::array<int, 2> feet_{};  // body indices of the feet
  std::vector<Eigen::Vector3d> contacts_;  // contact points (world), m
  Eigen::VectorXd phase_;      // per upper-body joint phase of the desired motion
  Eigen::VectorXd bias_phase_;
};

/// The balancing QP on `model` (which must outlive it): parameters read the model's fields.
struct AtlasLikeQp {
  Problem problem;
  Variable vdot, rho;
};
AtlasLikeQp build_atlas_like_qp(AtlasLikeModel& model, ProblemOptions options = {});

}  // namespace robodyn::qp::bench
