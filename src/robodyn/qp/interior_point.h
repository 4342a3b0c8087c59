// Primal-dual interior-point solver for convex QPs with positive semi-definite Hessians
// (zero included: linear programs), sparse or dense, with infeasibility certificates.
//
// Method: the homogeneous self-dual embedding of the QP (the form of Clarabel: P. Goulart,
// Y. Chen, "Clarabel: an interior-point solver for conic programs with quadratic
// objectives", 2024; for the embedding itself Ye, Todd & Mizuno 1994) on the conic form of
// conic_form.h, with Mehrotra's predictor-corrector (S. Mehrotra, SIAM J. Optim. 2, 1992).
// Unknowns (x, z, s, τ, κ) with s, z ≥ 0 on the inequality rows and τ, κ ≥ 0:
//   P x + Aᵀz + q τ = 0,   A x + s − b τ = 0,   qᵀx + bᵀz + xᵀPx/τ + κ = 0.
// τ > 0 at the limit gives the optimum (x/τ, z/τ); κ > 0 a certificate: bᵀz < 0 proves
// primal infeasibility (Aᵀz = 0, z ≥ 0), qᵀx < 0 unboundedness (Px = 0, Ax ∈ −K).
// Each iteration factors the quasi-definite KKT matrix [P + δI, Aᵀ; A, −(S/Z + δI)] once
// (sparse LDLᵀ with approximate-minimum-degree ordering, Eigen's SimplicialLDLT) and solves
// it three times, with iterative refinement against the unregularized matrix.
//
// Stopping rule, in the unscaled problem with x̄ = x/τ, z̄ = z/τ (max norms):
//   ‖A x̄ + s̄ − b‖ ≤ ε (1 + max(‖A x̄‖, ‖s̄‖, ‖b‖)),
//   ‖P x̄ + q + Aᵀz̄‖ ≤ ε (1 + max(‖P x̄‖, ‖q‖, ‖Aᵀz̄‖)),
//   |f_primal − f_dual| ≤ ε (1 + max(|f_primal|, |f_dual|)), ε = options.tolerance.
#pragma once

#include <memory>

#include "robodyn/qp/qp_solver.h"
#include "robodyn/qp/sparse_qp.h"

namespace robodyn::qp {

struct InteriorPointOptions {
  /// ε of the stopping rule (relative primal residual, dual residual and duality gap).
  double tolerance = 1e-9;
  /// A certificate is accepted when its normalized residual is below this.
  double infeasibility_tolerance = 1e-9;
  int max_iterations = 200;
  /// Passes of Ruiz equilibration (0: no scaling).
  int ruiz_iterations = 15;
  /// δ of the regularized KKT matrix (in the scaled problem).
  double static_regularization = 1e-9;
  /// Iterative-refinement steps per KKT solve (at most).
  int refinement_steps = 6;
};

class InteriorPointSolver final : public QpSolver {
 public:
  explicit InteriorPointSolver(InteriorPointOptions options = {});
  ~InteriorPointSolver() override;

  /// The sparse problem. Allocates (workspace proportional to the non-zeros).
  QpStatus solve(const SparseQp& qp, QpSolution& solution);

  // QpSolver: a dense problem is converted to the sparse form (allocates).
  void reserve(int n, int me, int mi) override;
  QpStatus solve(const DenseQp& qp, QpSolution& solution) override;
  void forget_warm_start() override {}
  std::string_view name() const override { return "interior-point"; }

  const InteriorPointOptions& options() const { return options_; }
  void set_options(const InteriorPointOptions& options) { options_ = options; }

  /// Residuals of the last solve in the stopping rule's relative measure.
  double primal_residual() const { return primal_residual_; }
  double dual_residual() const { return dual_residual_; }
  double duality_gap() const { return duality_gap_; }

 private:
  InteriorPointOptions options_;
  double primal_residual_ = 0, dual_residual_ = 0, duality_gap_ = 0;
};

}  // namespace robodyn::qp
