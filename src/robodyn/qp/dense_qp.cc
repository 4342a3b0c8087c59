#include "robodyn/qp/dense_qp.h"

#include <cstdarg>
#include <cstdio>
#include <limits>

namespace robodyn::qp {

void DenseQp::resize(int n, int me, int mi) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  hessian.setZero(n, n);
  linear.setZero(n);
  eq_matrix.setZero(me, n);
  eq_rhs.setZero(me);
  ineq_matrix.setZero(mi, n);
  ineq_lower.setConstant(mi, -kInf);
  ineq_upper.setConstant(mi, kInf);
  var_lower.setConstant(n, -kInf);
  var_upper.setConstant(n, kInf);
}

double DenseQp::objective(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  // Lower triangle column by column: no temporary, so solvers may call it in solve().
  const Eigen::Index n = x.size();
  double quadratic = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::Index below = n - j - 1;
    quadratic += x[j] * (0.5 * hessian(j, j) * x[j] +
                         hessian.col(j).tail(below).dot(x.tail(below)));
  }
  return quadratic + linear.dot(x);
}

std::string_view to_string(QpStatus status) {
  switch (status) {
    case QpStatus::kNotSolved: return "not_solved";
    case QpStatus::kOptimal: return "optimal";
    case QpStatus::kInfeasible: return "primal_infeasible";
    case QpStatus::kUnbounded: return "dual_infeasible";
    case QpStatus::kNotConvex: return "not_convex";
    case QpStatus::kMaxIterations: return "max_iterations";
    case QpStatus::kInvalidInput: return "invalid_input";
    case QpStatus::kNumericalError: return "numerical_error";
  }
  return "unknown";
}

void QpSolution::resize(int n, int me, int mi) {
  x.setZero(n);
  eq_dual.setZero(me);
  ineq_dual.setZero(mi);
  var_dual.setZero(n);
}

void QpSolution::set_message(const char* format, ...) {
  va_list args;
  va_start(args, format);
  std::vsnprintf(message_.data(), message_.size(), format, args);
  va_end(args);
}

void QpSolution::invalidate() {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  x.setConstant(kNaN);
  eq_dual.setConstant(kNaN);
  ineq_dual.setConstant(kNaN);
  var_dual.setConstant(kNaN);
  objective = kNaN;
}

}  // namespace robodyn::qp
