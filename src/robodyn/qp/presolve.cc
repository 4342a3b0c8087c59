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
  free_ranges_ = ranges_of(free_);
  kept_row_ranges_ = ranges_of(kept_rows_);
  fixed_value_.setZero(int(fixings_.size()));
}

std::vector<FixedVariablePresolve::Range> FixedVariablePresolve::ranges_of(const std::vector<int>& kept) {
  std::vector<Range> ranges;
  for (int k = 0; k < int(kept.size()); ++k) {
    if (!ranges.empty() && ranges.back().full + ranges.back().size == kept[k]) {
      ++ranges.back().size;
    } else {
      ranges.push_back({kept[k], k, 1});
    }
  }
  return ranges;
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
  // Block copies over the runs of kept indices (Eigen's indexed views would copy the
  // std::vector of indices, an allocation; runs also vectorize).
  for (const Range& c : free_ranges_) {
    for (const Range& r : free_ranges_) {
      reduced.hessian.block(r.reduced, c.reduced, r.size, c.size) = full.hessian.block(r.full, c.full, r.size, c.size);
    }
    reduced.linear.segment(c.reduced, c.size) = full.linear.segment(c.full, c.size);
    reduced.var_lower.segment(c.reduced, c.size) = full.var_lower.segment(c.full, c.size);
    reduced.var_upper.segment(c.reduced, c.size) = full.var_upper.segment(c.full, c.size);
    reduced.ineq_matrix.middleCols(c.reduced, c.size) = full.ineq_matrix.middleCols(c.full, c.size);
    for (const Range& r : kept_row_ranges_) {
      reduced.eq_matrix.block(r.reduced, c.reduced, r.size, c.size) = full.eq_matrix.block(r.full, c.full, r.size, c.size);
    }
  }
  for (const Range& r : kept_row_ranges_) reduced.eq_rhs.segment(r.reduced, r.size) = full.eq_rhs.segment(r.full, r.size);
  reduced.ineq_lower = full.ineq_lower;
  reduced.ineq_upper = full.ineq_upper;
  for (std::size_t k = 0; k < fixings_.size(); ++k) {
    const int j = fixings_[k].variable;
    const double x = fixed_value_[k];
    for (const Range& c : free_ranges_) {
      reduced.linear.segment(c.reduced, c.size) += x * full.hessian.col(j).segment(c.full, c.size);
    }
    for (const Range& r : kept_row_ranges_) {
      reduced.eq_rhs.segment(r.reduced, r.size) -= x * full.eq_matrix.col(j).segment(r.full, r.size);
    }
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
  for (const Range& c : free_ranges_) {
    out.x.segment(c.full, c.size) = reduced.x.segment(c.reduced, c.size);
    out.var_dual.segment(c.full, c.size) = reduced.var_dual.segment(c.reduced, c.size);
  }
  out.eq_dual.setZero();
  for (const Range& r : kept_row_ranges_) {
    out.eq_dual.segment(r.full, r.size) = reduced.eq_dual.segment(r.reduced, r.size);
  }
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
