#include "robodyn/qp/presolve.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "robodyn/common/error.h"

namespace robodyn::qp {

FixedVariablePresolve::FixedVariablePresolve(int n, int me, int mi, std::vector<Fixing> fixings)
    : n_(n), me_(me), mi_(mi), fixings_(std::move(fixings)) {
  std::vector<char> fixed(n, 0), fixing_row(me, 0);
  for (const Fixing& f : fixings_) {
    if (f.variable < 0 || f.variable >= n || f.row < 0 || f.row >= me) {
      throw Error("qp presolve: fixing (row " + std::to_string(f.row) + ", variable " +
                  std::to_string(f.variable) + ") out of range");
    }
    if (fixed[f.variable] || fixing_row[f.row]) {
      throw Error("qp presolve: variable " + std::to_string(f.variable) + " or row " +
                  std::to_string(f.row) + " is used by two fixings");
    }
    fixed[f.variable] = 1;
    fixing_row[f.row] = 1;
  }
  for (int j = 0; j < n; ++j) {
    if (!fixed[j]) free_.push_back(j);
  }
  for (int i = 0; i < me; ++i) {
    if (!fixing_row[i]) kept_rows_.push_back(i);
  }
  fixed_value_.setZero(int(fixings_.size()));
}

QpStatus FixedVariablePresolve::reduce(const DenseQp& full, DenseQp& reduced,
                                       QpSolution& solution) {
  const int mer = reduced_equalities();
  if (reduced_variables() != reduced.num_variables() || reduced.num_equalities() != mer ||
      reduced.num_inequalities() != mi_) {
    reduced.resize(reduced_variables(), mer, mi_);
  }
  for (std::size_t k = 0; k < fixings_.size(); ++k) {
    const Fixing& f = fixings_[k];
    const double alpha = full.eq_matrix(f.row, f.variable);
    if (alpha == 0.0 || !std::isfinite(alpha)) {
      solution.set_message("invalid input: equality row %d should fix variable %d but its "
                           "coefficient is %g", f.row, f.variable, alpha);
      return QpStatus::kInvalidInput;
    }
    const double x = full.eq_rhs[f.row] / alpha;
    const double slack = 1e-12 * std::max(1.0, std::abs(x));  // rounding of b/α
    if (x < full.var_lower[f.variable] - slack || x > full.var_upper[f.variable] + slack) {
      solution.set_message("infeasible: equality row %d fixes variable %d at %g, outside its "
                           "bounds [%g, %g]", f.row, f.variable, x, full.var_lower[f.variable],
                           full.var_upper[f.variable]);
      return QpStatus::kInfeasible;
    }
    fixed_value_[k] = x;
  }
  // Plain index loops: Eigen's indexed views copy a std::vector of indices (an allocation).
  const int nr = reduced_variables();
  for (int c = 0; c < nr; ++c) {
    const int jc = free_[c];
    for (int r = 0; r < nr; ++r) reduced.hessian(r, c) = full.hessian(free_[r], jc);
    reduced.linear[c] = full.linear[jc];
    reduced.var_lower[c] = full.var_lower[jc];
    reduced.var_upper[c] = full.var_upper[jc];
  }
  for (int r = 0; r < mer; ++r) {
    const int i = kept_rows_[r];
    for (int c = 0; c < nr; ++c) reduced.eq_matrix(r, c) = full.eq_matrix(i, free_[c]);
    reduced.eq_rhs[r] = full.eq_rhs[i];
  }
  for (int r = 0; r < mi_; ++r) {
    for (int c = 0; c < nr; ++c) reduced.ineq_matrix(r, c) = full.ineq_matrix(r, free_[c]);
  }
  reduced.ineq_lower = full.ineq_lower;
  reduced.ineq_upper = full.ineq_upper;
  for (std::size_t k = 0; k < fixings_.size(); ++k) {
    const int j = fixings_[k].variable;
    const double x = fixed_value_[k];
    for (int c = 0; c < nr; ++c) reduced.linear[c] += x * full.hessian(free_[c], j);
    for (int r = 0; r < mer; ++r) reduced.eq_rhs[r] -= x * full.eq_matrix(kept_rows_[r], j);
    reduced.ineq_lower -= x * full.ineq_matrix.col(j);
    reduced.ineq_upper -= x * full.ineq_matrix.col(j);
  }
  return QpStatus::kOptimal;
}

void FixedVariablePresolve::expand(const DenseQp& full, const QpSolution& reduced,
                                   QpSolution& out) const {
  if (out.x.size() != n_ || out.eq_dual.size() != me_ || out.ineq_dual.size() != mi_) {
    out.resize(n_, me_, mi_);
  }
  out.var_dual.setZero();
  for (std::size_t c = 0; c < free_.size(); ++c) {
    out.x[free_[c]] = reduced.x[c];
    out.var_dual[free_[c]] = reduced.var_dual[c];
  }
  out.eq_dual.setZero();
  for (std::size_t r = 0; r < kept_rows_.size(); ++r) out.eq_dual[kept_rows_[r]] = reduced.eq_dual[r];
  out.ineq_dual = reduced.ineq_dual;
  for (std::size_t k = 0; k < fixings_.size(); ++k) out.x[fixings_[k].variable] = fixed_value_[k];
  // Row j of H x + g + A_eqᵀ y_eq + Aᵀ y_A + α y_fix = 0 gives the fixing row's dual.
  for (const Fixing& f : fixings_) {
    const int j = f.variable;
    const double gradient = full.hessian.col(j).dot(out.x) + full.linear[j] +
                            full.eq_matrix.col(j).dot(out.eq_dual) +
                            full.ineq_matrix.col(j).dot(out.ineq_dual);
    out.eq_dual[f.row] = -gradient / full.eq_matrix(f.row, f.variable);
  }
  out.objective = full.objective(out.x);
  out.iterations = reduced.iterations;
  out.status = reduced.status;
}

}  // namespace robodyn::qp
