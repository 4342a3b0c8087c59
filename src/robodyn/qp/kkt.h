// Karush–Kuhn–Tucker residuals of a DenseQp solution (sign convention of dense_qp.h), in the
// max norm: the certificate tests, benchmarks and `robodyn qp-solve` check.
#pragma once

#include "robodyn/qp/dense_qp.h"

namespace robodyn::qp {

struct KktResiduals {
  double stationarity = 0;     // ‖H x + g + A_eqᵀ y_eq + Aᵀ y_A + y_x‖∞
  double primal = 0;           // largest violation of an equality, general constraint or bound
  double dual = 0;             // largest multiplier of the wrong sign (or on an infinite bound)
  double complementarity = 0;  // largest |y_i| × distance of row i from the bound y_i pushes on
  double max() const;
};

/// Residuals of `solution` for `qp`. Allocates temporaries (not for hot paths).
KktResiduals kkt_residuals(const DenseQp& qp, const QpSolution& solution);

}  // namespace robodyn::qp
