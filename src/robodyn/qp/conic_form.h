// A SparseQp rewritten for the interior-point method (interior_point.h) as
//
//   minimize ½ x̂ᵀP̂x̂ + q̂ᵀx̂   subject to   Â x̂ + ŝ = b̂,   ŝ ∈ {0}^m₀ × ℝ₊^(m−m₀),
//
// one conic row per finite side of every constraint: an equality (or l = u) is a zero-cone
// row, an upper bound "a·x ≤ u" the row (a, u), a lower bound "a·x ≥ l" the row (−a, −l);
// variable bounds are rows of the identity. The data are equilibrated first (modified Ruiz
// scaling: D. Ruiz, "A scaling algorithm to equilibrate both rows and columns norms in
// matrices", RAL-TR-2001-034; the symmetric variant for KKT matrices used by OSQP, Stellato
// et al. 2020, §5.1), so that x = D x̂, the rows of Â are R·(rows of A)·D, and the objective
// is multiplied by c:
//   P̂ = c D H D,  q̂ = c D g,  Â = R A D,  b̂ = R b.
// The maps back (solution, duals, certificates) are in ConicForm's member functions.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "robodyn/qp/sparse_qp.h"

namespace robodyn::qp {

struct ConicForm {
  enum class Origin : int8_t { kEquality, kRowUpper, kRowLower, kRowFixed, kVarUpper, kVarLower, kVarFixed };

  int n = 0;       // variables
  int m = 0;       // conic rows
  int m_zero = 0;  // rows [0, m_zero) are the zero cone (equalities)
  SparseMatrix p_upper;      // P̂, upper triangle (n×n)
  SparseMatrix a;            // Â (m×n)
  Eigen::VectorXd q, b;      // q̂ (n), b̂ (m)
  Eigen::VectorXd d;         // variable scaling D (n)
  Eigen::VectorXd r;         // row scaling R per conic row (m): Â_k = R_k · (original row) · D
  double c = 1.0;            // objective scaling
  std::vector<Origin> origin;  // per conic row: where it came from
  std::vector<int> index;      // per conic row: the row of A_eq / A, or the variable

  /// Builds the scaled conic form (`ruiz_iterations` passes of equilibration).
  static ConicForm build(const SparseQp& qp, int ruiz_iterations);

  /// Adds the conic multipliers w (m), mapped to the QP's rows, to the duals of `s`
  /// (sign convention of dense_qp.h): eq, upper, fixed: +w; lower: −w.
  void add_duals(const Eigen::VectorXd& w, QpSolution& s) const;
};

}  // namespace robodyn::qp
