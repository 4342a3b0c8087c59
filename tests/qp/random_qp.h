// Seeded random QPs that are well posed by construction (tests only): H = MᵀM + δI is
// positive definite, and every constraint is built around a known point x_feasible, so the
// problem is feasible; some bounds are one-sided or absent.
#pragma once

#include <Eigen/Dense>
#include <limits>
#include <random>

#include "robodyn/qp/dense_qp.h"

namespace robodyn::qp::testing {

struct RandomQpSizes {
  int n, me, mi;
};

inline DenseQp random_qp(RandomQpSizes sizes, unsigned seed) {
  const int n = sizes.n, me = sizes.me, mi = sizes.mi;
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  auto randn = [&](int r, int c) {
    Eigen::MatrixXd m(r, c);
    for (int j = 0; j < c; ++j)
      for (int i = 0; i < r; ++i) m(i, j) = normal(rng);
    return m;
  };
  constexpr double kInf = std::numeric_limits<double>::infinity();
  DenseQp qp(n, me, mi);
  const Eigen::MatrixXd m = randn(n, n);
  qp.hessian = m.transpose() * m / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
  qp.linear = randn(n, 1) * 3.0;
  const Eigen::VectorXd x_feasible = randn(n, 1) * 0.5;
  qp.eq_matrix = randn(me, n);
  qp.eq_rhs = qp.eq_matrix * x_feasible;
  qp.ineq_matrix = randn(mi, n);
  const Eigen::VectorXd ax = qp.ineq_matrix * x_feasible;
  for (int k = 0; k < mi; ++k) {
    const double kind = uniform(rng);
    qp.ineq_lower[k] = kind < 0.8 ? ax[k] - uniform(rng) : -kInf;
    qp.ineq_upper[k] = kind > 0.2 ? ax[k] + uniform(rng) : kInf;
  }
  for (int i = 0; i < n; ++i) {
    const double kind = uniform(rng);
    if (kind < 0.3) continue;  // free variable
    qp.var_lower[i] = x_feasible[i] - 0.5 * uniform(rng);
    qp.var_upper[i] = kind < 0.6 ? kInf : x_feasible[i] + 0.5 * uniform(rng);
  }
  return qp;
}

}  // namespace robodyn::qp::testing

namespace robodyn::qp::testing {

// A positive semi-definite variant: H = MᵀM/n with M of `rank` rows (rank 0: an LP), every
// variable boxed around x_feasible so that the problem is bounded.
inline DenseQp random_psd_qp(RandomQpSizes sizes, int rank, unsigned seed) {
  DenseQp qp = random_qp(sizes, seed);
  std::mt19937 rng(seed + 1000);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const int n = sizes.n;
  Eigen::MatrixXd m(rank, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < rank; ++i) m(i, j) = normal(rng);
  qp.hessian = m.transpose() * m / n;
  for (int i = 0; i < n; ++i) {
    const double center = std::isfinite(qp.var_lower[i]) ? qp.var_lower[i] + 0.25 : 0.0;
    if (!std::isfinite(qp.var_lower[i])) qp.var_lower[i] = center - 1.0 - uniform(rng);
    if (!std::isfinite(qp.var_upper[i])) qp.var_upper[i] = qp.var_lower[i] + 1.0 + uniform(rng);
  }
  // Re-centre the rows on a point inside the box so the problem stays feasible.
  const Eigen::VectorXd inside = 0.5 * (qp.var_lower + qp.var_upper);
  qp.eq_rhs = qp.eq_matrix * inside;
  const Eigen::VectorXd ax = qp.ineq_matrix * inside;
  for (int k = 0; k < qp.num_inequalities(); ++k) {
    if (std::isfinite(qp.ineq_lower[k])) qp.ineq_lower[k] = ax[k] - uniform(rng);
    if (std::isfinite(qp.ineq_upper[k])) qp.ineq_upper[k] = ax[k] + uniform(rng);
  }
  return qp;
}

}  // namespace robodyn::qp::testing
