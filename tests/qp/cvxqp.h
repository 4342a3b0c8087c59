// The CVXQP family of the Maros–Mészáros convex QP collection (CUTE problems CVXQP1–3 by
// N. Gould; I. Maros, C. Mészáros, "A repository of convex quadratic programming
// problems", Optimization Methods and Software 11–12, 1999), generated from its defining
// formulas rather than read from a file (so a 10⁴-variable instance costs no repository
// space):
//   minimize   Σ_{i=1..N} (i/2) (x_i + x_{(2i−1) mod N + 1} + x_{(3i−1) mod N + 1})²
//   subject to x_i + 2 x_{(4i−1) mod N + 1} + 3 x_{(5i−1) mod N + 1} = 6,  i = 1..M,
//              0.1 ≤ x ≤ 10,
// with M = N/2 (CVXQP1), N/4 (CVXQP2) or 3N/4 (CVXQP3). The collection's table of optimal
// values (e.g. CVXQP1_S, N = 100: 1.1590718e+04) is the oracle.
#pragma once

#include <Eigen/SparseCore>
#include <vector>

#include "robodyn/qp/sparse_qp.h"

namespace robodyn::qp::testing {

inline SparseQp cvxqp(int variant, int n) {
  const int m = variant == 1 ? n / 2 : variant == 2 ? n / 4 : 3 * n / 4;
  SparseQp qp(n, m, 0);
  auto index = [n](long long k) { return static_cast<int>(k % n); };  // 0-based (k mod N + 1) − 1
  std::vector<Eigen::Triplet<double>> h, a;
  for (int i = 1; i <= n; ++i) {
    const int idx[3] = {i - 1, index(2LL * i - 1), index(3LL * i - 1)};
    const double weight = i;  // ½·i·(aᵀx)² has Hessian i·a aᵀ
    for (int p : idx) {
      for (int q : idx) {
        if (p >= q) h.emplace_back(p, q, weight);
      }
    }
  }
  for (int i = 1; i <= m; ++i) {
    a.emplace_back(i - 1, i - 1, 1.0);
    a.emplace_back(i - 1, index(4LL * i - 1), 2.0);
    a.emplace_back(i - 1, index(5LL * i - 1), 3.0);
  }
  qp.hessian.setFromTriplets(h.begin(), h.end());  // repeated indices add up
  qp.eq_matrix.setFromTriplets(a.begin(), a.end());
  qp.eq_rhs.setConstant(6.0);
  qp.var_lower.setConstant(0.1);
  qp.var_upper.setConstant(10.0);
  return qp;
}

}  // namespace robodyn::qp::testing
