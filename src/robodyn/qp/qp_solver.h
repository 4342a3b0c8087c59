// The interface every QP backend implements, so the modelling layer (problem.h) and the
// controllers can swap solvers. A backend preallocates in reserve(); solve() must not
// allocate for problems of the reserved size.
#pragma once

#include <string_view>

#include "robodyn/qp/dense_qp.h"

namespace robodyn::qp {

class QpSolver {
 public:
  virtual ~QpSolver() = default;

  /// Preallocates the workspace for n variables, me equalities and mi general constraints.
  virtual void reserve(int n, int me, int mi) = 0;

  /// Solves `qp` into `solution` (resized if needed) and returns solution.status. Never
  /// throws on bad data: sizes or NaN problems come back as QpStatus::kInvalidInput.
  virtual QpStatus solve(const DenseQp& qp, QpSolution& solution) = 0;

  /// Drops what the next solve would reuse from the previous one (active set, factors).
  virtual void forget_warm_start() = 0;

  virtual std::string_view name() const = 0;
};

}  // namespace robodyn::qp
