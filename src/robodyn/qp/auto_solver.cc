#include "robodyn/qp/auto_solver.h"

namespace robodyn::qp {

std::string_view to_string(QpMethod method) {
  switch (method) {
    case QpMethod::kAuto: return "auto";
    case QpMethod::kActiveSet: return "active-set";
    case QpMethod::kInteriorPoint: return "interior-point";
  }
  return "unknown";
}

AutoSolver::AutoSolver(AutoSolverOptions options)
    : options_(options), active_set_(options.active_set), interior_point_(options.interior_point) {}

void AutoSolver::reserve(int n, int me, int mi) {
  if (options_.method != QpMethod::kInteriorPoint) active_set_.reserve(n, me, mi);
}

// Only kAuto falls back, and only where the interior-point method can do better: a
// Hessian that is not positive definite (it may be semi-definite) or an exhausted
// active-set iteration limit. Infeasibility found by the active-set method is certified.
bool AutoSolver::falls_back(QpStatus status) const {
  return options_.method == QpMethod::kAuto &&
         (status == QpStatus::kNotConvex || status == QpStatus::kMaxIterations);
}

QpStatus AutoSolver::solve(const DenseQp& qp, QpSolution& solution) {
  const bool active_set =
      options_.method == QpMethod::kActiveSet ||
      (options_.method == QpMethod::kAuto && qp.num_variables() <= options_.dense_limit);
  if (active_set) {
    last_method_ = QpMethod::kActiveSet;
    const QpStatus status = active_set_.solve(qp, solution);
    if (!falls_back(status)) return status;
  }
  last_method_ = QpMethod::kInteriorPoint;
  return interior_point_.solve(qp, solution);
}

QpStatus AutoSolver::solve(const SparseQp& qp, QpSolution& solution) {
  const bool active_set =
      options_.method == QpMethod::kActiveSet ||
      (options_.method == QpMethod::kAuto && qp.num_variables() <= options_.dense_limit);
  if (active_set) {
    last_method_ = QpMethod::kActiveSet;
    const QpStatus status = active_set_.solve(to_dense(qp), solution);
    if (!falls_back(status)) return status;
  }
  last_method_ = QpMethod::kInteriorPoint;
  return interior_point_.solve(qp, solution);
}

}  // namespace robodyn::qp
