// Public convex QPs and LPs with published optimal objectives (tests/data/qp/public/README.md):
// netlib's KB2 (an LP: H = 0), Maros–Mészáros QPTEST, and the Maros–Mészáros CVXQP family
// generated from its formulas (sparse, n up to 1000 here). Every problem goes through
// read_qps (files) and the automatic method choice, and must reach
// |f − f*| ≤ 1e-6·max(1, |f*|) with relative residuals ≤ 1e-9.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cvxqp.h"
#include "robodyn/qp/auto_solver.h"
#include "robodyn/qp/qps_reader.h"

namespace robodyn::qp {
namespace {

void expect_published_optimum(const SparseQp& qp, double constant, double published, const std::string& what) {
  AutoSolver solver;
  QpSolution s;
  ASSERT_EQ(solver.solve(qp, s), QpStatus::kOptimal) << what << ": " << s.message();
  const double f = s.objective + constant;
  EXPECT_LE(std::abs(f - published), 1e-6 * std::max(1.0, std::abs(published)))
      << what << ": f = " << f << ", published " << published;
  const RelativeAccuracy a = relative_accuracy(qp, s);
  EXPECT_LE(a.max(), 1e-9) << what << ": primal " << a.primal_residual << ", dual " << a.dual_residual
                           << ", gap " << a.duality_gap;
}

void expect_file_optimum(const std::string& file, double published) {
  const QpsProblem p = read_qps(std::string(ROBODYN_QP_TEST_DATA) + "/public/" + file);
  expect_published_optimum(p.qp, p.objective_constant, published, file);
}

TEST(PublicSuite, NetlibKb2) { expect_file_optimum("kb2.mps", -1.7499001299e+03); }

TEST(PublicSuite, MarosMeszarosQptest) {
  const QpsProblem p = read_qps(std::string(ROBODYN_QP_TEST_DATA) + "/public/qptest.qps");
  EXPECT_EQ(p.name, "QP example");  // a NAME with a blank in it
  expect_file_optimum("qptest.qps", 4.3718750e+00);
}

// The collection's table: CVXQP{1,2,3}_S (N = 100) and _M (N = 1000).
TEST(PublicSuite, MarosMeszarosCvxqpSmall) {
  expect_published_optimum(testing::cvxqp(1, 100), 0.0, 1.1590718e+04, "CVXQP1_S");
  expect_published_optimum(testing::cvxqp(2, 100), 0.0, 8.1209405e+03, "CVXQP2_S");
  expect_published_optimum(testing::cvxqp(3, 100), 0.0, 1.1943432e+04, "CVXQP3_S");
}

TEST(PublicSuite, MarosMeszarosCvxqpMediumSparse) {
  expect_published_optimum(testing::cvxqp(1, 1000), 0.0, 1.0875116e+06, "CVXQP1_M");
  expect_published_optimum(testing::cvxqp(2, 1000), 0.0, 8.2015543e+05, "CVXQP2_M");
  expect_published_optimum(testing::cvxqp(3, 1000), 0.0, 1.3628287e+06, "CVXQP3_M");
}

}  // namespace
}  // namespace robodyn::qp
