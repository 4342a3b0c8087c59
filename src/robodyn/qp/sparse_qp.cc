#include "robodyn/qp/sparse_qp.h"

#include <algorithm>
#include <cmath>

namespace robodyn::qp {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

bool finite_bound(double v) { return std::abs(v) < kInfiniteBound; }

// Residuals of one two-sided row (as in kkt.cc, with |bound| ≥ 1e20 meaning absent).
void two_sided(double value, double lower, double upper, double y, KktResiduals& out) {
  if (finite_bound(lower)) out.primal = std::max(out.primal, lower - value);
  if (finite_bound(upper)) out.primal = std::max(out.primal, value - upper);
  if (y > 0) {
    if (!finite_bound(upper)) {
      out.dual = std::max(out.dual, y);
    } else {
      out.complementarity = std::max(out.complementarity, y * std::abs(upper - value));
    }
  } else if (y < 0) {
    if (!finite_bound(lower)) {
      out.dual = std::max(out.dual, -y);
    } else {
      out.complementarity = std::max(out.complementarity, -y * std::abs(value - lower));
    }
  }
}

// σ contribution of a multiplier y on [lower, upper]; +∞ when y pushes on an absent bound.
double support(double y, double lower, double upper) {
  if (y > 0) return finite_bound(upper) ? y * upper : kInf;
  if (y < 0) return finite_bound(lower) ? y * lower : kInf;
  return 0.0;
}

// How far a recession direction's row value v = a·d leaves the cone of [lower, upper]:
// an upper bound needs v ≤ 0, a lower bound v ≥ 0.
double recession_violation(double v, double lower, double upper) {
  double out = 0.0;
  if (finite_bound(upper)) out = std::max(out, v);
  if (finite_bound(lower)) out = std::max(out, -v);
  return out;
}
}  // namespace

SparseQp::SparseQp(int n, int me, int mi)
    : hessian(n, n),
      linear(Eigen::VectorXd::Zero(n)),
      eq_matrix(me, n),
      eq_rhs(Eigen::VectorXd::Zero(me)),
      ineq_matrix(mi, n),
      ineq_lower(Eigen::VectorXd::Constant(mi, -kInf)),
      ineq_upper(Eigen::VectorXd::Constant(mi, kInf)),
      var_lower(Eigen::VectorXd::Constant(n, -kInf)),
      var_upper(Eigen::VectorXd::Constant(n, kInf)) {}

long long SparseQp::nonzeros() const {
  return static_cast<long long>(hessian.nonZeros()) + eq_matrix.nonZeros() + ineq_matrix.nonZeros();
}

Eigen::VectorXd hessian_times(const SparseMatrix& lower, const Eigen::VectorXd& x) {
  return lower.selfadjointView<Eigen::Lower>() * x;
}

double SparseQp::objective(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  const Eigen::VectorXd hx = hessian_times(hessian, x);
  return 0.5 * x.dot(hx) + linear.dot(x);
}

DenseQp to_dense(const SparseQp& qp) {
  DenseQp out;
  const Eigen::MatrixXd lower = Eigen::MatrixXd(qp.hessian.triangularView<Eigen::Lower>());
  out.hessian = lower;
  out.hessian.triangularView<Eigen::StrictlyUpper>() = lower.transpose();
  out.linear = qp.linear;
  out.eq_matrix = RowMatrixXd(qp.eq_matrix);
  out.eq_rhs = qp.eq_rhs;
  out.ineq_matrix = RowMatrixXd(qp.ineq_matrix);
  auto infinite = [](Eigen::VectorXd v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      if (!finite_bound(v[i])) v[i] = v[i] > 0 ? kInf : -kInf;
    }
    return v;
  };
  out.ineq_lower = infinite(qp.ineq_lower);
  out.ineq_upper = infinite(qp.ineq_upper);
  out.var_lower = infinite(qp.var_lower);
  out.var_upper = infinite(qp.var_upper);
  return out;
}

SparseQp to_sparse(const DenseQp& qp) {
  SparseQp out;
  out.hessian = Eigen::MatrixXd(qp.hessian.triangularView<Eigen::Lower>()).sparseView(1.0, 0.0);
  out.linear = qp.linear;
  out.eq_matrix = Eigen::MatrixXd(qp.eq_matrix).sparseView(1.0, 0.0);
  out.eq_rhs = qp.eq_rhs;
  out.ineq_matrix = Eigen::MatrixXd(qp.ineq_matrix).sparseView(1.0, 0.0);
  out.ineq_lower = qp.ineq_lower;
  out.ineq_upper = qp.ineq_upper;
  out.var_lower = qp.var_lower;
  out.var_upper = qp.var_upper;
  return out;
}

KktResiduals kkt_residuals(const SparseQp& qp, const QpSolution& s) {
  KktResiduals out;
  const Eigen::VectorXd gradient = hessian_times(qp.hessian, s.x) + qp.linear +
                                   qp.eq_matrix.transpose() * s.eq_dual +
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
      !s.var_dual.allFinite()) {
    out.stationarity = kInf;
  }
  return out;
}

double RelativeAccuracy::max() const {
  return std::max({primal_residual, dual_residual, duality_gap});
}

RelativeAccuracy relative_accuracy(const SparseQp& qp, const QpSolution& s) {
  RelativeAccuracy out;
  if (!s.x.allFinite() || !s.eq_dual.allFinite() || !s.ineq_dual.allFinite() ||
      !s.var_dual.allFinite()) {
    out.primal_residual = out.dual_residual = out.duality_gap = kInf;
    return out;
  }
  double violation = 0, value_size = s.x.lpNorm<Eigen::Infinity>(), bound_size = 0;
  double wrong_sign = 0, sigma = 0;
  auto row = [&](double value, double lower, double upper, double y) {
    value_size = std::max(value_size, std::abs(value));
    if (finite_bound(lower)) {
      violation = std::max(violation, lower - value);
      bound_size = std::max(bound_size, std::abs(lower));
    }
    if (finite_bound(upper)) {
      violation = std::max(violation, value - upper);
      bound_size = std::max(bound_size, std::abs(upper));
    }
    const double contribution = support(y, lower, upper);
    if (contribution == kInf) {
      wrong_sign = std::max(wrong_sign, std::abs(y));
    } else {
      sigma += contribution;
    }
  };
  const Eigen::VectorXd eq_value = qp.eq_matrix * s.x;
  for (int i = 0; i < qp.num_equalities(); ++i) {
    value_size = std::max(value_size, std::abs(eq_value[i]));
    violation = std::max(violation, std::abs(eq_value[i] - qp.eq_rhs[i]));
    bound_size = std::max(bound_size, std::abs(qp.eq_rhs[i]));
    sigma += qp.eq_rhs[i] * s.eq_dual[i];
  }
  const Eigen::VectorXd ax = qp.ineq_matrix * s.x;
  for (int k = 0; k < qp.num_inequalities(); ++k) row(ax[k], qp.ineq_lower[k], qp.ineq_upper[k], s.ineq_dual[k]);
  for (int i = 0; i < qp.num_variables(); ++i) row(s.x[i], qp.var_lower[i], qp.var_upper[i], s.var_dual[i]);
  out.primal_residual = violation / (1.0 + std::max(value_size, bound_size));
  const Eigen::VectorXd hx = hessian_times(qp.hessian, s.x);
  const Eigen::VectorXd aty = qp.eq_matrix.transpose() * s.eq_dual +
                              qp.ineq_matrix.transpose() * s.ineq_dual + s.var_dual;
  const double stationarity = (hx + qp.linear + aty).lpNorm<Eigen::Infinity>();
  out.dual_residual = std::max(stationarity, wrong_sign) /
                      (1.0 + std::max({hx.lpNorm<Eigen::Infinity>(), qp.linear.lpNorm<Eigen::Infinity>(),
                                       aty.lpNorm<Eigen::Infinity>()}));
  const double xhx = s.x.dot(hx);
  const double f_primal = 0.5 * xhx + qp.linear.dot(s.x);
  const double f_dual = -0.5 * xhx - sigma;
  out.duality_gap =
      std::abs(f_primal - f_dual) / (1.0 + std::max(std::abs(f_primal), std::abs(f_dual)));
  return out;
}

CertificateCheck check_primal_infeasibility(const SparseQp& qp, const QpSolution& s) {
  CertificateCheck out;
  if (!s.eq_dual.allFinite() || !s.ineq_dual.allFinite() || !s.var_dual.allFinite()) return out;
  double sigma = qp.eq_rhs.dot(s.eq_dual);
  for (int k = 0; k < qp.num_inequalities(); ++k) {
    sigma += support(s.ineq_dual[k], qp.ineq_lower[k], qp.ineq_upper[k]);
  }
  for (int i = 0; i < qp.num_variables(); ++i) {
    sigma += support(s.var_dual[i], qp.var_lower[i], qp.var_upper[i]);
  }
  if (!(sigma < 0)) return out;
  out.has_negative_support = true;
  const Eigen::VectorXd combination = qp.eq_matrix.transpose() * s.eq_dual +
                                      qp.ineq_matrix.transpose() * s.ineq_dual + s.var_dual;
  out.residual = combination.lpNorm<Eigen::Infinity>() / -sigma;
  return out;
}

CertificateCheck check_dual_infeasibility(const SparseQp& qp, const QpSolution& s) {
  CertificateCheck out;
  if (!s.x.allFinite()) return out;
  const double sigma = qp.linear.dot(s.x);
  if (!(sigma < 0)) return out;
  out.has_negative_support = true;
  double r = hessian_times(qp.hessian, s.x).lpNorm<Eigen::Infinity>();
  if (qp.num_equalities() > 0) r = std::max(r, (qp.eq_matrix * s.x).lpNorm<Eigen::Infinity>());
  const Eigen::VectorXd ad = qp.ineq_matrix * s.x;
  for (int k = 0; k < qp.num_inequalities(); ++k) {
    r = std::max(r, recession_violation(ad[k], qp.ineq_lower[k], qp.ineq_upper[k]));
  }
  for (int i = 0; i < qp.num_variables(); ++i) {
    r = std::max(r, recession_violation(s.x[i], qp.var_lower[i], qp.var_upper[i]));
  }
  out.residual = r / -sigma;
  return out;
}

}  // namespace robodyn::qp
