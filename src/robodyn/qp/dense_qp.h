// The dense convex QP every solver backend accepts, its solution and its status.
//
//   minimize    ½ xᵀ H x + gᵀ x
//   subject to  A_eq x = b_eq                 (equalities)
//               l_A ≤ A x ≤ u_A               (two-sided general constraints)
//               l_x ≤ x ≤ u_x                 (native variable bounds)
//
// Infinite bounds (±∞) mean "no bound". Duals follow the OSQP sign convention, so that the
// KKT stationarity condition reads
//   H x + g + A_eqᵀ y_eq + Aᵀ y_A + y_x = 0,
// with y_A[i] ≥ 0 when the upper bound u_A[i] is active, y_A[i] ≤ 0 when the lower bound is
// active, and 0 when neither is (likewise for y_x). Equality duals are free.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string_view>

namespace robodyn::qp {

using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Problem data of a dense QP with n variables, me equalities and mi general constraints.
struct DenseQp {
  Eigen::MatrixXd hessian;           // H (n×n), symmetric PD (PSD with regularization); lower triangle read
  Eigen::VectorXd linear;            // g (n)
  RowMatrixXd eq_matrix;             // A_eq (me×n), one constraint per row
  Eigen::VectorXd eq_rhs;            // b_eq (me)
  RowMatrixXd ineq_matrix;           // A (mi×n), one constraint per row
  Eigen::VectorXd ineq_lower;        // l_A (mi), may hold -∞
  Eigen::VectorXd ineq_upper;        // u_A (mi), may hold +∞
  Eigen::VectorXd var_lower;         // l_x (n), may hold -∞
  Eigen::VectorXd var_upper;         // u_x (n), may hold +∞

  DenseQp() = default;
  DenseQp(int n, int me, int mi) { resize(n, me, mi); }

  /// Sets the sizes; matrices become zero, bounds ±∞ (no bound).
  void resize(int n, int me, int mi);

  int num_variables() const { return static_cast<int>(linear.size()); }
  int num_equalities() const { return static_cast<int>(eq_rhs.size()); }
  int num_inequalities() const { return static_cast<int>(ineq_lower.size()); }

  /// ½ xᵀ H x + gᵀ x.
  double objective(const Eigen::Ref<const Eigen::VectorXd>& x) const;
};

enum class QpStatus {
  kNotSolved,      // no solve has run yet
  kOptimal,        // x and the duals satisfy the KKT conditions within the tolerances
  kInfeasible,     // no x satisfies the constraints
  kUnbounded,      // the objective decreases without bound on the feasible set
  kNotConvex,      // H is not positive definite (and no regularization makes it so)
  kMaxIterations,  // the iteration limit was reached first
  kInvalidInput,   // wrong sizes, NaN data or lower > upper where that is not infeasibility
  kNumericalError, // the solver broke down numerically before reaching a conclusion
};

/// The status names of `robodyn qp-solve --json`: "optimal", "primal_infeasible",
/// "dual_infeasible" (unbounded), "not_convex", "max_iterations", "invalid_input",
/// "numerical_error", "not_solved".
std::string_view to_string(QpStatus status);

/// The answer of a solve. When status != kOptimal every number here is NaN (never garbage
/// that looks like a solution) and `message()` says what went wrong — except for the
/// certificates of an infeasible problem: with kInfeasible the duals may hold a Farkas ray
/// y (A_eqᵀy_eq + Aᵀy_A + y_x = 0 with a negative support b_eqᵀy_eq + Σ u·y⁺ − l·y⁻;
/// NaN when the solver had none), and with kUnbounded x may hold a ray d (Hd = 0, A_eq d = 0,
/// A d and d in the recession cone of the bounds, gᵀd < 0). check_primal_infeasibility and
/// check_dual_infeasibility (sparse_qp.h) verify them.
struct QpSolution {
  Eigen::VectorXd x;          // primal solution (n)
  Eigen::VectorXd eq_dual;    // y_eq (me)
  Eigen::VectorXd ineq_dual;  // y_A (mi)
  Eigen::VectorXd var_dual;   // y_x (n)
  double objective = 0;       // ½ xᵀ H x + gᵀ x at x (without regularization)
  int iterations = 0;         // active-set changes (additions + removals) in the last solve
  QpStatus status = QpStatus::kNotSolved;

  void resize(int n, int me, int mi);
  std::string_view message() const { return message_.data(); }
  /// Sets the message (truncated to the fixed buffer; never allocates).
  void set_message(const char* format, ...) __attribute__((format(printf, 2, 3)));
  /// Fills every number with NaN, for non-optimal exits.
  void invalidate();

 private:
  std::array<char, 256> message_{};
};

}  // namespace robodyn::qp
