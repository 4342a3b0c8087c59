// Presolve by substitution of fixed variables: an equality row α·x_j = b that involves a
// single variable fixes x_j = b/α; the variable and the row leave the solver's problem and
// their contributions move to the right-hand sides:
//   H_r = H_FF,  g_r = g_F + H_FX x_X,  b_r = b − A_X x_X  (for every other row).
// The dual of a fixing row is recovered afterwards from row j of the stationarity
// condition. On the Atlas balancing QP this removes the 21 joint- and pelvis-task rows and
// halves the solve time (docs/qp.md).
//
// Which rows fix which variables is decided once (from the structure); reduce() and
// expand() then run allocation-free at every solve.
#pragma once

#include <vector>

#include "robodyn/qp/dense_qp.h"

namespace robodyn::qp {

class FixedVariablePresolve {
 public:
  struct Fixing {
    int row;       // equality row of the full problem
    int variable;  // the only variable in that row
  };

  FixedVariablePresolve() = default;
  /// Full sizes and the fixings; each variable may be fixed by one row only (throws
  /// robodyn::Error otherwise).
  FixedVariablePresolve(int n, int me, int mi, std::vector<Fixing> fixings);

  int reduced_variables() const { return int(free_.size()); }
  int reduced_equalities() const { return int(kept_rows_.size()); }
  int fixed_variables() const { return int(fixings_.size()); }

  /// Writes the reduced problem into `reduced` (resized on the first call only). Returns
  /// kOptimal, or kInfeasible / kInvalidInput with the reason in `solution`'s message when
  /// a fixed value leaves its bounds or a fixing coefficient is zero.
  QpStatus reduce(const DenseQp& full, DenseQp& reduced, QpSolution& solution);

  /// Maps an optimal solution of the reduced problem back to the full one, duals of the
  /// fixing rows included; full.hessian must be symmetric (both triangles).
  void expand(const DenseQp& full, const QpSolution& reduced, QpSolution& out) const;

 private:
  struct Range {  // kept indices [full, full + size) ↔ reduced [reduced, reduced + size)
    int full, reduced, size;
  };
  static std::vector<Range> ranges_of(const std::vector<int>& kept);

  int n_ = 0, me_ = 0, mi_ = 0;
  std::vector<Fixing> fixings_;
  std::vector<int> free_;       // variables kept, in order
  std::vector<int> kept_rows_;  // equality rows kept, in order
  std::vector<Range> free_ranges_, kept_row_ranges_;  // the same as runs
  Eigen::VectorXd fixed_value_;  // x_j per fixing
};

}  // namespace robodyn::qp
