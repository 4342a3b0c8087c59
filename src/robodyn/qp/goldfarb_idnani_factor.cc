// The factorization step of the Goldfarb–Idnani solver (goldfarb_idnani.h): H = U Uᵀ with U
// upper triangular, computed as the Cholesky factor L̃ of the order-reversed matrix
// P H P = L̃ L̃ᵀ (P the reversal), then J₀ = U⁻ᵀ = P L̃⁻ᵀ P, which is lower triangular.
// Skipped when H is bitwise unchanged since the last factorization.
#include <cmath>
#include <limits>

#include "robodyn/qp/goldfarb_idnani.h"

namespace robodyn::qp {

bool GoldfarbIdnaniSolver::factor_hessian(const DenseQp& qp, QpSolution& solution) {
  const double eps = options_.hessian_regularization;
  if (factor_valid_ && eps == factored_regularization_ &&
      qp.hessian == factored_hessian_) {
    reused_factorization_ = true;
    return true;
  }
  reused_factorization_ = false;
  factor_valid_ = false;
  factored_hessian_ = qp.hessian;
  const int n = n_;
  for (int j = 0; j < n; ++j) {  // L̃ factors the reversed lower triangle: P H P
    for (int i = j; i < n; ++i) cholesky_(i, j) = qp.hessian(n - 1 - j, n - 1 - i);
  }
  cholesky_.diagonal().array() += eps;
  // Left-looking Cholesky, one matrix-vector product per column: at these sizes it beats
  // Eigen's blocked LLT, whose 8-wide blocks spend more in packing than in arithmetic.
  // A pivot at rounding level (≤ ε·max diag) means H is singular to working precision.
  const double pivot_floor =
      std::numeric_limits<double>::epsilon() * (n > 0 ? cholesky_.diagonal().cwiseAbs().maxCoeff() : 0.0);
  bool positive_definite = true;
  int failed_variable = -1;
  double failed_pivot = 0.0;
  for (int j = 0; j < n && positive_definite; ++j) {
    if (j > 0) {
      cholesky_.col(j).tail(n - j).noalias() -=
          cholesky_.block(j, 0, n - j, j) * cholesky_.row(j).head(j).transpose();
    }
    const double pivot = cholesky_(j, j);
    if (!(pivot > pivot_floor) || !std::isfinite(pivot)) {
      positive_definite = false;
      failed_variable = n - 1 - j;
      failed_pivot = pivot;
      break;
    }
    cholesky_(j, j) = std::sqrt(pivot);
    cholesky_.col(j).tail(n - j - 1) /= cholesky_(j, j);
  }
  if (!positive_definite) {
    solution.set_message(
        "not convex: the Hessian%s is not positive definite (Cholesky pivot %g at variable "
        "%d); for a positive semi-definite problem set hessian_regularization > 0",
        eps > 0 ? " plus regularization" : "", failed_pivot, failed_variable);
    return false;
  }
  // L̃⁻¹ row by row: row i is −L̃(i, 0:i) L̃⁻¹(0:i, 0:i) / L̃(i, i), one triangular
  // matrix-vector product per row (n calls, n³/6 multiply-adds).
  for (int i = 0; i < n; ++i) {
    const double inverse_diagonal = 1.0 / cholesky_(i, i);
    if (i > 0) {
      work_.head(i).noalias() = inverse_.topLeftCorner(i, i).triangularView<Eigen::Lower>().transpose() *
                                cholesky_.row(i).head(i).transpose();
      inverse_.row(i).head(i) = -inverse_diagonal * work_.head(i).transpose();
    }
    inverse_(i, i) = inverse_diagonal;
  }
  j_initial_.setZero();
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) j_initial_(i, j) = inverse_(n - 1 - j, n - 1 - i);
  }
  factored_regularization_ = eps;
  factor_valid_ = true;
  return true;
}

}  // namespace robodyn::qp
