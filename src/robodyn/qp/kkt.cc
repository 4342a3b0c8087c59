#include "robodyn/qp/kkt.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace robodyn::qp {
namespace {
// Residuals of one two-sided row with value `value`, bounds [lower, upper] and multiplier y.
void two_sided(double value, double lower, double upper, double y, KktResiduals& out) {
  out.primal = std::max({out.primal, lower - value, value - upper});
  if (y > 0) {
    if (std::isinf(upper)) {
      out.dual = std::max(out.dual, y);
    } else {
      out.complementarity = std::max(out.complementarity, y * std::abs(upper - value));
    }
  } else if (y < 0) {
    if (std::isinf(lower)) {
      out.dual = std::max(out.dual, -y);
    } else {
      out.complementarity = std::max(out.complementarity, -y * std::abs(value - lower));
    }
  }
}
}  // namespace

double KktResiduals::max() const {
  return std::max({stationarity, primal, dual, complementarity});
}

KktResiduals kkt_residuals(const DenseQp& qp, const QpSolution& s) {
  KktResiduals out;
  const Eigen::VectorXd gradient = qp.hessian.selfadjointView<Eigen::Lower>() * s.x +
                                   qp.linear + qp.eq_matrix.transpose() * s.eq_dual +
                                   qp.ineq_matrix.transpose() * s.ineq_dual + s.var_dual;
  out.stationarity = gradient.lpNorm<Eigen::Infinity>();
  if (qp.num_equalities() > 0) {
    out.primal = (qp.eq_matrix * s.x - qp.eq_rhs).lpNorm<Eigen::Infinity>();
  }
  const Eigen::VectorXd ax = qp.ineq_matrix * s.x;
  for (int k = 0; k < qp.num_inequalities(); ++k) {
    two_sided(ax[k], qp.ineq_lower[k], qp.ineq_upper[k], s.ineq_dual[k], out);
  }
  for (int i = 0; i < qp.num_variables(); ++i) {
    two_sided(s.x[i], qp.var_lower[i], qp.var_upper[i], s.var_dual[i], out);
  }
  if (!s.x.allFinite() || !s.eq_dual.allFinite() || !s.ineq_dual.allFinite() ||
      !s.var_dual.allFinite()) {  // NaN anywhere: never report a NaN solution as converged
    out.stationarity = std::numeric_limits<double>::infinity();
  }
  return out;
}

}  // namespace robodyn::qp
