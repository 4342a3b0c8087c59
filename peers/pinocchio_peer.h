// PinocchioPeer: Pinocchio (the shared peer kit, or an install; -DROBODYN_PINOCCHIO_DIR)
// loaded by its own URDF parser from the same file as robodyn, with the state conversions
// between the two conventions and the Pinocchio calls robodyn-bench times, one function per
// row of the table. Pinocchio's headers stay in pinocchio_peer.cc (they cost ~50 s and
// ~1.8 GB to compile), so the benchmark and the conventions test include only this file.
//
// Conventions (docs/dynamics.md, "Pinocchio side by side"):
//   free flyer   robodyn q = [qw qx qy qz  x y z], v = [ω_B; v_B]
//                Pinocchio q = [x y z  qx qy qz qw], v = [v_B; ω_B]  (both in the body frame)
//   joints       matched by name; Pinocchio orders them depth-first through the URDF tree.
//                Revolute and prismatic: one coordinate each in both; a continuous joint is
//                (cos θ, sin θ) in Pinocchio's q.
// So robodyn's v = P v_pin for a permutation P (constant), and M, c, τ, v̇, ∂τ/∂(q, v),
// ∂v̇/∂(q, v) and M⁻¹ map through P on rows and columns (the q-tangent of both is the
// body-frame perturbation; for the free flyer SE(3) exp and robodyn's q ⊕ δ agree to first
// order). Spatial 6-rows are [linear; angular] in Pinocchio, [angular; linear] in robodyn.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

namespace robodyn {
class Mechanism;
}

namespace robodyn::peers {

class PinocchioPeer {
 public:
  // Pinocchio's own storage types for the results returned by reference (Data::Matrix6x,
  // Data::RowMatrixXs): declaring them as MatrixXd would return a converted temporary, a
  // dangling reference and a copy inside every timed call.
  using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;
  using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  /// Loads `urdf_path` with pinocchio::urdf::buildModel (a free flyer as root joint if
  /// `floating`), and matches its joints to `mechanism`'s by name (robodyn::Error naming
  /// the first one that does not match).
  PinocchioPeer(const std::string& urdf_path, bool floating, const Mechanism& mechanism);
  ~PinocchioPeer();
  PinocchioPeer(const PinocchioPeer&) = delete;
  PinocchioPeer& operator=(const PinocchioPeer&) = delete;

  int nq() const;  ///< Pinocchio's (differs from robodyn's for continuous joints)
  int nv() const;
  /// Pinocchio's frame id of a URDF link (robodyn::Error if there is none).
  std::size_t frame_id(const std::string& link) const;

  // --- conversions from robodyn's conventions (sizes: robodyn's nq / nv) --------------
  Eigen::VectorXd to_pinocchio_q(const Eigen::VectorXd& q) const;
  /// v, v̇ and τ all map by the same permutation.
  Eigen::VectorXd to_pinocchio_v(const Eigen::VectorXd& v) const;
  Eigen::VectorXd from_pinocchio_v(const Eigen::VectorXd& v_pin) const;
  /// An nv × nv matrix indexed by v on both sides (M, ∂τ/∂v, M⁻¹, …).
  Eigen::MatrixXd from_pinocchio_vv(const Eigen::MatrixXd& A_pin) const;
  /// A 6 × nv matrix of spatial rows (Jacobians, A_G): rows to [angular; linear], columns by P.
  Eigen::MatrixXd from_pinocchio_6v(const Eigen::MatrixXd& A_pin) const;

  // --- the rows of robodyn-bench, in Pinocchio's coordinates (q_pin, v_pin, ...) ------
  /// crba (WORLD convention), then the strict lower triangle filled: data.M.
  const Eigen::MatrixXd& mass_matrix(const Eigen::VectorXd& q);
  /// nonLinearEffects: data.nle.
  const Eigen::VectorXd& dynamics_bias(const Eigen::VectorXd& q, const Eigen::VectorXd& v);
  /// rnea: data.tau.
  const Eigen::VectorXd& inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                          const Eigen::VectorXd& a);
  /// crba + nonLinearEffects + the lower triangle (Pinocchio has no combined pass in the
  /// kit: computeAllTerms is not built); M in data.M, the bias returned.
  const Eigen::VectorXd& mass_matrix_and_bias(const Eigen::VectorXd& q, const Eigen::VectorXd& v);
  /// aba (WORLD convention): data.ddq.
  const Eigen::VectorXd& forward_dynamics_aba(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                              const Eigen::VectorXd& tau);
  /// computeCentroidalMap (centre of mass included): data.Ag, 6 × nv, [linear; angular].
  const Matrix6Xd& momentum_matrix(const Eigen::VectorXd& q);
  /// computeFrameJacobian(LOCAL_WORLD_ALIGNED) of `frame`, forward kinematics of its support
  /// included, into J (6 × nv, [linear; angular]); columns off the support are left as they
  /// are (zero J once: they never change).
  void foot_jacobian(const Eigen::VectorXd& q, std::size_t frame, Eigen::Matrix<double, 6, Eigen::Dynamic>& J);
  /// computeRNEADerivatives: data.dtau_dq, data.dtau_dv (and M's upper triangle).
  void rnea_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a);
  /// computeABADerivatives: data.ddq_dq, data.ddq_dv, data.Minv (full), data.ddq.
  void aba_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& tau);

  // Results of the last calls (Pinocchio's coordinates).
  const RowMatrixXd& dtau_dq() const;
  const RowMatrixXd& dtau_dv() const;
  const RowMatrixXd& ddq_dq() const;
  const RowMatrixXd& ddq_dv() const;
  Eigen::MatrixXd minv() const;
  const Eigen::VectorXd& ddq() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace robodyn::peers
