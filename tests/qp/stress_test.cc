// Stress: long seeded sequences of random QPs whose data change a lot between solves (so
// the hot start must drop and re-add constraints, and previously active rows may have
// become dependent or infinite), with duplicated rows mixed in. Every solve must certify,
// and the warm-started solver must agree with a cold one.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "random_qp.h"
#include "robodyn/qp/goldfarb_idnani.h"
#include "robodyn/qp/kkt.h"

namespace robodyn::qp {
namespace {

TEST(Stress, WarmStartThroughLargeChanges) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  int solves = 0, infeasible = 0;
  for (int sequence = 0; sequence < 40; ++sequence) {
    const int n = 5 + int(uniform(rng) * 60), me = int(uniform(rng) * n / 3), mi = int(uniform(rng) * 2 * n);
    DenseQp qp = testing::random_qp({n, me, mi}, 100 + sequence);
    if (mi >= 2) {  // duplicate a row, so that degenerate vertices occur
      qp.ineq_matrix.row(mi - 1) = qp.ineq_matrix.row(0);
      qp.ineq_lower[mi - 1] = qp.ineq_lower[0];
      qp.ineq_upper[mi - 1] = qp.ineq_upper[0];
    }
    const Eigen::VectorXd original_upper = qp.ineq_upper;
    Eigen::VectorXd row_scale = Eigen::VectorXd::Ones(mi);
    GoldfarbIdnaniSolver warm;
    for (int step = 0; step < 15; ++step) {
      // Large random changes that keep the problem feasible: the gradient, upper bounds
      // switched off and on again, rows rescaled together with their bounds.
      for (int i = 0; i < n; ++i) qp.linear[i] += 2.0 * normal(rng);
      for (int k = 0; k < mi; ++k) {
        if (uniform(rng) < 0.2) {
          qp.ineq_upper[k] = std::isinf(qp.ineq_upper[k]) ? row_scale[k] * original_upper[k] : kInf;
        }
        if (uniform(rng) < 0.1) {
          const double factor = 1.0 + uniform(rng);
          row_scale[k] *= factor;
          qp.ineq_matrix.row(k) *= factor;
          qp.ineq_lower[k] *= factor;
          qp.ineq_upper[k] *= factor;
        }
      }
      QpSolution a, b;
      const QpStatus sa = warm.solve(qp, a);
      const QpStatus sb = GoldfarbIdnaniSolver().solve(qp, b);
      ++solves;
      ASSERT_EQ(sa, sb) << "sequence " << sequence << " step " << step << ": " << a.message() << " / "
                        << b.message();
      if (sa != QpStatus::kOptimal) {
        ++infeasible;
        ADD_FAILURE() << "n=" << n << " me=" << me << " mi=" << mi << ": " << a.message();
        continue;
      }
      const double scale = std::max({1.0, qp.linear.lpNorm<Eigen::Infinity>(), a.ineq_dual.lpNorm<Eigen::Infinity>(),
                                     a.var_dual.lpNorm<Eigen::Infinity>(), a.eq_dual.lpNorm<Eigen::Infinity>()});
      // As in the random-QP tests: cond(H) ≤ ~50, O(1) data → 1e-9 relative is ample.
      EXPECT_LE(kkt_residuals(qp, a).max(), 1e-9 * scale) << "sequence " << sequence << " step " << step;
      EXPECT_LE((a.x - b.x).lpNorm<Eigen::Infinity>(), 1e-8) << "sequence " << sequence << " step " << step;
    }
  }
  EXPECT_EQ(solves, 600);
  EXPECT_EQ(infeasible, 0);  // feasible by construction: a non-optimal status is a bug
}

}  // namespace
}  // namespace robodyn::qp
