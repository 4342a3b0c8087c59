// The solver that picks the method (ProblemOptions::method, `robodyn qp-solve --method`):
//
//   kActiveSet      Goldfarb–Idnani (goldfarb_idnani.h): dense, strictly convex (H positive
//                   definite), warm-started, allocation-free — the control QPs;
//   kInteriorPoint  the homogeneous interior-point method (interior_point.h): sparse, any
//                   positive semi-definite H (LPs too), certificates of infeasibility;
//   kAuto           the active-set method on dense problems of at most `dense_limit`
//                   variables, falling back to the interior-point method when H is not
//                   positive definite or the active-set method runs out of iterations; the
//                   interior-point method on larger problems.
#pragma once

#include <string_view>

#include "robodyn/qp/goldfarb_idnani.h"
#include "robodyn/qp/interior_point.h"
#include "robodyn/qp/qp_solver.h"
#include "robodyn/qp/sparse_qp.h"

namespace robodyn::qp {

enum class QpMethod { kAuto, kActiveSet, kInteriorPoint };

/// "auto", "active-set", "interior-point".
std::string_view to_string(QpMethod method);

struct AutoSolverOptions {
  QpMethod method = QpMethod::kAuto;
  /// kAuto: problems with more variables go to the interior-point method (the active-set
  /// method needs n² memory and O(n³) time to factor H).
  int dense_limit = 500;
  GoldfarbIdnaniOptions active_set;
  InteriorPointOptions interior_point;
};

class AutoSolver final : public QpSolver {
 public:
  explicit AutoSolver(AutoSolverOptions options = {});

  void reserve(int n, int me, int mi) override;
  /// Allocates nothing on the active-set path once reserved; the interior-point path
  /// allocates (its workspace follows the sparsity of the data).
  QpStatus solve(const DenseQp& qp, QpSolution& solution) override;
  /// A sparse problem: small ones are made dense for the active-set method (kAuto).
  QpStatus solve(const SparseQp& qp, QpSolution& solution);
  void forget_warm_start() override { active_set_.forget_warm_start(); }
  std::string_view name() const override { return "auto"; }

  /// The method of the last solve (kActiveSet or kInteriorPoint).
  QpMethod last_method() const { return last_method_; }
  GoldfarbIdnaniSolver& active_set() { return active_set_; }
  InteriorPointSolver& interior_point() { return interior_point_; }
  const AutoSolverOptions& options() const { return options_; }

 private:
  bool falls_back(QpStatus status) const;

  AutoSolverOptions options_;
  GoldfarbIdnaniSolver active_set_;
  InteriorPointSolver interior_point_;
  QpMethod last_method_ = QpMethod::kAuto;
};

}  // namespace robodyn::qp
