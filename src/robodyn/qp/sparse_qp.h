// The sparse form of the convex QP of dense_qp.h, for large problems (the interior-point
// path and the QPS reader keep memory proportional to the non-zeros):
//
//   minimize    ½ xᵀ H x + gᵀ x
//   subject to  A_eq x = b_eq,   l_A ≤ A x ≤ u_A,   l_x ≤ x ≤ u_x
//
// H is read from its lower triangle (entries above the diagonal are ignored). Bounds of
// magnitude ≥ kInfiniteBound (1e20, the MPS convention for "no bound") count as absent.
// Duals and certificates use the sign convention of dense_qp.h.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <limits>

#include "robodyn/qp/dense_qp.h"
#include "robodyn/qp/kkt.h"

namespace robodyn::qp {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// Bounds at or beyond this magnitude mean "no bound".
inline constexpr double kInfiniteBound = 1e20;

struct SparseQp {
  SparseMatrix hessian;       // H (n×n), lower triangle read
  Eigen::VectorXd linear;     // g (n)
  SparseMatrix eq_matrix;     // A_eq (me×n)
  Eigen::VectorXd eq_rhs;     // b_eq (me)
  SparseMatrix ineq_matrix;   // A (mi×n)
  Eigen::VectorXd ineq_lower; // l_A (mi)
  Eigen::VectorXd ineq_upper; // u_A (mi)
  Eigen::VectorXd var_lower;  // l_x (n)
  Eigen::VectorXd var_upper;  // u_x (n)

  SparseQp() = default;
  /// Sizes set, matrices empty, bounds ±∞.
  SparseQp(int n, int me, int mi);

  int num_variables() const { return static_cast<int>(linear.size()); }
  int num_equalities() const { return static_cast<int>(eq_rhs.size()); }
  int num_inequalities() const { return static_cast<int>(ineq_lower.size()); }
  /// Non-zeros of H's lower triangle, A_eq and A.
  long long nonzeros() const;

  /// ½ xᵀ H x + gᵀ x.
  double objective(const Eigen::Ref<const Eigen::VectorXd>& x) const;
};

/// The same problem with dense matrices (n² memory: for small problems).
DenseQp to_dense(const SparseQp& qp);
/// The same problem with sparse matrices (exact zeros dropped).
SparseQp to_sparse(const DenseQp& qp);

/// Hx with H given by its lower triangle.
Eigen::VectorXd hessian_times(const SparseMatrix& lower, const Eigen::VectorXd& x);

/// KKT residuals (kkt.h) of a solution of a sparse problem. Allocates.
KktResiduals kkt_residuals(const SparseQp& qp, const QpSolution& solution);

/// The accuracy contract of a solution (max norms; y the duals, σ(y) = b_eqᵀy_eq +
/// Σ u·max(y, 0) + l·min(y, 0) over rows and bounds):
///   primal_residual = largest violation of a constraint / (1 + max(‖(A_eq x, A x, x)‖,
///                     ‖finite b, l, u‖)),
///   dual_residual   = max(‖Hx + g + Aᵀy‖, largest y pushing on an absent bound) /
///                     (1 + max(‖Hx‖, ‖g‖, ‖Aᵀy‖)),
///   duality_gap     = |f − f_dual| / (1 + max(|f|, |f_dual|)), f_dual = −½xᵀHx − σ(y).
/// A solve reported optimal meets 1e-9 in all three unless the problem is too badly
/// conditioned for double precision (then the figures say so).
struct RelativeAccuracy {
  double primal_residual = 0, dual_residual = 0, duality_gap = 0;
  double max() const;
};
RelativeAccuracy relative_accuracy(const SparseQp& qp, const QpSolution& solution);

/// How well a certificate proves what it claims (both in the max norm, relative):
///   primal infeasibility (duals y of the solution): r = ‖A_eqᵀy_eq + Aᵀy_A + y_x‖∞ must be
///     ≈ 0 while the support σ = b_eqᵀy_eq + Σ u·max(y, 0) + l·min(y, 0) < 0 (no y > 0 on an
///     absent upper bound, no y < 0 on an absent lower bound);
///   dual infeasibility (ray d in x): r = max(‖Hd‖∞, ‖A_eq d‖∞, the violation of A d and d
///     against the recession cone of the bounds) ≈ 0 while σ = gᵀd < 0.
/// Both are returned for a certificate scaled so that σ = −1 (valid when σ < 0 before
/// scaling): `residual` ≤ ~1e-6 certifies.
struct CertificateCheck {
  bool has_negative_support = false;  // σ < 0 before scaling
  double residual = std::numeric_limits<double>::infinity();  // after scaling σ to −1
};
CertificateCheck check_primal_infeasibility(const SparseQp& qp, const QpSolution& solution);
CertificateCheck check_dual_infeasibility(const SparseQp& qp, const QpSolution& solution);

}  // namespace robodyn::qp
