// The Goldfarb–Idnani solver: KKT certificates on seeded random problems (cold and warm),
// closed-form answers, infeasible / unbounded / non-convex detection, degenerate problems,
// zero allocation per solve.
#include "robodyn/qp/goldfarb_idnani.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "allocation_counter.h"
#include "random_qp.h"
#include "robodyn/qp/kkt.h"

namespace robodyn::qp {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Scale of the data: residuals are compared relative to the size of H, g and the duals.
double scale_of(const DenseQp& qp, const QpSolution& s) {
  return std::max({1.0, qp.hessian.lpNorm<Eigen::Infinity>(), qp.linear.lpNorm<Eigen::Infinity>(),
                   s.ineq_dual.lpNorm<Eigen::Infinity>(), s.var_dual.lpNorm<Eigen::Infinity>(),
                   s.eq_dual.lpNorm<Eigen::Infinity>()});
}

// The random problems have cond(H) ≤ ~50 and O(1) data, so backward-stable Givens updates
// leave residuals near n·1e-16·cond ≈ 1e-12; 1e-9 relative leaves room for n = 200 and
// for the 1e-10 feasibility tolerance of the solver.
constexpr double kKktTolerance = 1e-9;

class RandomQp : public ::testing::TestWithParam<testing::RandomQpSizes> {};

TEST_P(RandomQp, ColdSolveSatisfiesKkt) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const DenseQp qp = testing::random_qp(GetParam(), seed);
    GoldfarbIdnaniSolver solver;
    QpSolution solution;
    ASSERT_EQ(solver.solve(qp, solution), QpStatus::kOptimal) << solution.message();
    const KktResiduals kkt = kkt_residuals(qp, solution);
    const double scale = scale_of(qp, solution);
    EXPECT_LE(kkt.stationarity, kKktTolerance * scale) << "seed " << seed;
    EXPECT_LE(kkt.primal, kKktTolerance * scale) << "seed " << seed;
    EXPECT_LE(kkt.dual, kKktTolerance * scale) << "seed " << seed;
    EXPECT_LE(kkt.complementarity, kKktTolerance * scale) << "seed " << seed;
    EXPECT_NEAR(solution.objective, qp.objective(solution.x), 1e-12 * scale);
  }
}

TEST_P(RandomQp, WarmSolveOfDriftingProblemMatchesColdSolve) {
  DenseQp qp = testing::random_qp(GetParam(), 42);
  GoldfarbIdnaniSolver warm;
  QpSolution warm_solution, cold_solution;
  ASSERT_EQ(warm.solve(qp, warm_solution), QpStatus::kOptimal) << warm_solution.message();
  const int cold_iterations = warm_solution.iterations;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1e-3);
  int warm_iterations = 0;
  for (int step = 0; step < 5; ++step) {
    for (int i = 0; i < qp.linear.size(); ++i) qp.linear[i] += noise(rng);
    for (int k = 0; k < qp.ineq_matrix.rows(); ++k) qp.ineq_matrix(k, k % qp.linear.size()) += noise(rng);
    ASSERT_EQ(warm.solve(qp, warm_solution), QpStatus::kOptimal) << warm_solution.message();
    GoldfarbIdnaniSolver cold;
    ASSERT_EQ(cold.solve(qp, cold_solution), QpStatus::kOptimal);
    // Strictly convex: the minimizer is unique, so both paths must find the same x; the
    // difference is bounded by the KKT tolerance times cond(H) ≈ 50.
    EXPECT_LE((warm_solution.x - cold_solution.x).lpNorm<Eigen::Infinity>(), 1e-8);
    EXPECT_LE(kkt_residuals(qp, warm_solution).max(),
              kKktTolerance * scale_of(qp, warm_solution));
    warm_iterations = std::max(warm_iterations, warm_solution.iterations);
  }
  if (cold_iterations > 4) {
    EXPECT_LT(warm_iterations, cold_iterations);
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, RandomQp,
                         ::testing::Values(testing::RandomQpSizes{5, 1, 4},
                                           testing::RandomQpSizes{5, 0, 10},
                                           testing::RandomQpSizes{20, 5, 30},
                                           testing::RandomQpSizes{50, 10, 80},
                                           testing::RandomQpSizes{100, 30, 150},
                                           testing::RandomQpSizes{200, 40, 250}));

// min ½‖x − c‖² subject to x ≥ 0 has the solution x = max(c, 0) and bound duals
// y = min(c, 0) (stationarity x − c + y = 0).
TEST(GoldfarbIdnani, ProjectionOntoOrthantInClosedForm) {
  const int n = 6;
  DenseQp qp(n, 0, 0);
  Eigen::VectorXd c(n);
  c << 1.5, -2.0, 0.25, -0.5, 3.0, -1e-3;
  qp.hessian.setIdentity();
  qp.linear = -c;
  qp.var_lower.setZero();
  GoldfarbIdnaniSolver solver;
  QpSolution s;
  ASSERT_EQ(solver.solve(qp, s), QpStatus::kOptimal);
  EXPECT_LE((s.x - c.cwiseMax(0.0)).lpNorm<Eigen::Infinity>(), 1e-14);
  EXPECT_LE((s.var_dual - c.cwiseMin(0.0)).lpNorm<Eigen::Infinity>(), 1e-14);
}

// The same projection written as general two-sided rows −∞ < x_i ≤ ... and an equality:
// min ½‖x − c‖² s.t. Σx = 1 has x = c + (1 − Σc)/n.
TEST(GoldfarbIdnani, EqualityConstrainedProjectionInClosedForm) {
  const int n = 4;
  DenseQp qp(n, 1, 0);
  Eigen::VectorXd c(n);
  c << 0.3, -1.0, 2.0, 0.7;
  qp.hessian.setIdentity();
  qp.linear = -c;
  qp.eq_matrix.setOnes();
  qp.eq_rhs << 1.0;
  GoldfarbIdnaniSolver solver;
  QpSolution s;
  ASSERT_EQ(solver.solve(qp, s), QpStatus::kOptimal);
  const Eigen::VectorXd expected = c.array() + (1.0 - c.sum()) / n;
  EXPECT_LE((s.x - expected).lpNorm<Eigen::Infinity>(), 1e-14);
  EXPECT_NEAR(s.eq_dual[0], (c.sum() - 1.0) / n, 1e-14);
}

TEST(GoldfarbIdnani, ReportsInfeasibleGeneralRows) {
  DenseQp qp(2, 0, 2);
  qp.hessian.setIdentity();
  qp.ineq_matrix << 1, 1, 1, 1;
  qp.ineq_lower << 1, -kInf;
  qp.ineq_upper << kInf, 0;  // x1 + x2 ≥ 1 and x1 + x2 ≤ 0
  GoldfarbIdnaniSolver solver;
  QpSolution s;
  EXPECT_EQ(solver.solve(qp, s), QpStatus::kInfeasible);
  EXPECT_NE(s.message().find("infeasible"), std::string_view::npos) << s.message();
  EXPECT_TRUE(std::isnan(s.x[0]));
  EXPECT_TRUE(std::isnan(s.objective));
}

TEST(GoldfarbIdnani, ReportsInfeasibleBoundsAndRowsTogether) {
  DenseQp qp(3, 0, 1);
  qp.hessian.setIdentity();
  qp.var_lower.setZero();
  qp.var_upper.setConstant(1.0);
  qp.ineq_matrix << 1, 1, 1;
  qp.ineq_lower << 3.5;  // needs more than the box allows
  GoldfarbIdnaniSolver solver;
  QpSolution s;
  EXPECT_EQ(solver.solve(qp, s), QpStatus::kInfeasible) << s.message();
}

TEST(GoldfarbIdnani, ReportsInconsistentRedundantEqualities) {
  DenseQp qp(2, 2, 0);
  qp.hessian.setIdentity();
  qp.eq_matrix << 1, 2, 2, 4;
  qp.eq_rhs << 1, 3;  // the second row is twice the first but its rhs is not
  GoldfarbIdnaniSolver solver;
  QpSolution s;
  EXPECT_EQ(solver.solve(qp, s), QpStatus::kInfeasible);
  EXPECT_NE(s.message().find("equality row 1"), std::string_view::npos) << s.message();
}

TEST(GoldfarbIdnani, ReportsCrossedBounds) {
  DenseQp qp(2, 0, 0);
  qp.hessian.setIdentity();
  qp.var_lower << 0, 2;
  qp.var_upper << 1, 1;
  GoldfarbIdnaniSolver solver;
  QpSolution s;
  EXPECT_EQ(solver.solve(qp, s), QpStatus::kInfeasible);
  EXPECT_NE(s.message().find("variable 1"), std::string_view::npos) << s.message();
}

TEST(GoldfarbIdnani, ReportsNotConvexWithoutRegularization) {
  DenseQp qp(2, 0, 0);
  qp.hessian << 1, 0, 0, -1;
  GoldfarbIdnaniSolver solver;
  QpSolution s;
  EXPECT_EQ(solver.solve(qp, s), QpStatus::kNotConvex);
  EXPECT_NE(s.message().find("positive definite"), std::string_view::npos) << s.message();
}

// A PSD Hessian (a zero direction) without regularization is not accepted: its Cholesky
// pivot is zero, and the message points at the variable.
TEST(GoldfarbIdnani, ReportsSemidefiniteHessianWithoutRegularization) {
  DenseQp qp(3, 0, 0);
  qp.hessian << 1, 1, 0, 1, 1, 0, 0, 0, 2;  // x1 = −x2 is a flat direction
  GoldfarbIdnaniSolver solver;
  QpSolution s;
  EXPECT_EQ(solver.solve(qp, s), QpStatus::kNotConvex);
  EXPECT_NE(s.message().find("hessian_regularization"), std::string_view::npos) << s.message();
}

TEST(GoldfarbIdnani, ReportsUnboundedLinearProgramWithRegularization) {
  DenseQp qp(2, 0, 1);  // minimize −x1 − x2 subject to x1 − x2 ≤ 1: unbounded along (1, 1)
  qp.linear << -1, -1;
  qp.ineq_matrix << 1, -1;
  qp.ineq_upper << 1;
  GoldfarbIdnaniOptions options;
  options.hessian_regularization = 1e-8;
  GoldfarbIdnaniSolver solver(options);
  QpSolution s;
  EXPECT_EQ(solver.solve(qp, s), QpStatus::kUnbounded) << s.message();
  EXPECT_TRUE(std::isnan(s.x[0]));
}

// A bounded PSD problem (H singular) solves with regularization; the solution moves by
// O(ε‖x‖) = 1e-9 × O(1), hence the 1e-7 tolerance.
TEST(GoldfarbIdnani, SolvesBoundedSemidefiniteProblemWithRegularization) {
  DenseQp qp(2, 0, 0);  // minimize ½x1² − x2 subject to x2 ≤ 2
  qp.hessian << 1, 0, 0, 0;
  qp.linear << -1, -1;
  qp.var_upper << kInf, 2;
  GoldfarbIdnaniOptions options;
  options.hessian_regularization = 1e-9;
  GoldfarbIdnaniSolver solver(options);
  QpSolution s;
  ASSERT_EQ(solver.solve(qp, s), QpStatus::kOptimal) << s.message();
  EXPECT_NEAR(s.x[0], 1.0, 1e-7);
  EXPECT_NEAR(s.x[1], 2.0, 1e-7);
  EXPECT_NEAR(s.var_dual[1], 1.0, 1e-7);
}

// Duplicated rows, a redundant equality and a degenerate vertex (three constraints active
// in two dimensions) must still solve with a valid certificate.
TEST(GoldfarbIdnani, SolvesDegenerateProblems) {
  DenseQp qp(2, 2, 4);
  qp.hessian.setIdentity();
  qp.linear << -3, -3;              // pulls towards (3, 3)
  qp.eq_matrix << 1, -1, 2, -2;     // x1 = x2, stated twice
  qp.eq_rhs << 0, 0;
  qp.ineq_matrix << 1, 1, 1, 1, 1, 0, 0, 1;  // x1 + x2 ≤ 2 (twice), x1 ≤ 1, x2 ≤ 1
  qp.ineq_upper << 2, 2, 1, 1;
  GoldfarbIdnaniSolver solver;
  QpSolution s;
  ASSERT_EQ(solver.solve(qp, s), QpStatus::kOptimal) << s.message();
  EXPECT_NEAR(s.x[0], 1.0, 1e-14);
  EXPECT_NEAR(s.x[1], 1.0, 1e-14);
  // Residuals are rounding-level here: data are small integers.
  EXPECT_LE(kkt_residuals(qp, s).max(), 1e-12);

  // Random degenerate problem: every inequality row appears twice.
  DenseQp random = testing::random_qp({30, 5, 20}, 3);
  DenseQp doubled(30, 10, 40);
  doubled.hessian = random.hessian;
  doubled.linear = random.linear;
  doubled.eq_matrix << random.eq_matrix, 2.0 * random.eq_matrix;
  doubled.eq_rhs << random.eq_rhs, 2.0 * random.eq_rhs;
  doubled.ineq_matrix << random.ineq_matrix, random.ineq_matrix;
  doubled.ineq_lower << random.ineq_lower, random.ineq_lower;
  doubled.ineq_upper << random.ineq_upper, random.ineq_upper;
  doubled.var_lower = random.var_lower;
  doubled.var_upper = random.var_upper;
  QpSolution single, twice;
  ASSERT_EQ(GoldfarbIdnaniSolver().solve(random, single), QpStatus::kOptimal);
  ASSERT_EQ(solver.solve(doubled, twice), QpStatus::kOptimal) << twice.message();
  EXPECT_LE((single.x - twice.x).lpNorm<Eigen::Infinity>(), 1e-9);
  EXPECT_LE(kkt_residuals(doubled, twice).max(), kKktTolerance * scale_of(doubled, twice));
}

// Equal lower and upper bounds (a disabled contact's 0 ≤ ρ ≤ 0, or l = u on a general
// row) pin the value; either side may carry the multiplier.
TEST(GoldfarbIdnani, SolvesEqualLowerAndUpperBounds) {
  DenseQp qp = testing::random_qp({30, 3, 20}, 31);
  QpSolution free_solution;
  ASSERT_EQ(GoldfarbIdnaniSolver().solve(qp, free_solution), QpStatus::kOptimal);
  for (int i : {2, 7, 11}) qp.var_lower[i] = qp.var_upper[i] = free_solution.x[i] + 0.3;
  qp.ineq_lower[4] = qp.ineq_upper[4] = qp.ineq_matrix.row(4).dot(free_solution.x) - 0.2;
  GoldfarbIdnaniSolver solver;
  QpSolution s;
  for (int round = 0; round < 2; ++round) {  // cold, then warm from the pinned active set
    ASSERT_EQ(solver.solve(qp, s), QpStatus::kOptimal) << s.message();
    for (int i : {2, 7, 11}) EXPECT_NEAR(s.x[i], qp.var_lower[i], 1e-12);
    EXPECT_NEAR(qp.ineq_matrix.row(4).dot(s.x), qp.ineq_lower[4], 1e-10);
    EXPECT_LE(kkt_residuals(qp, s).max(), kKktTolerance * scale_of(qp, s));
  }
}

TEST(GoldfarbIdnani, ReusesFactorizationWhenHessianUnchanged) {
  DenseQp qp = testing::random_qp({20, 3, 10}, 5);
  GoldfarbIdnaniSolver solver;
  QpSolution first, second;
  ASSERT_EQ(solver.solve(qp, first), QpStatus::kOptimal);
  EXPECT_FALSE(solver.reused_factorization());
  qp.linear *= 1.01;
  ASSERT_EQ(solver.solve(qp, second), QpStatus::kOptimal);
  EXPECT_TRUE(solver.reused_factorization());
  qp.hessian(3, 3) += 0.5;
  ASSERT_EQ(solver.solve(qp, second), QpStatus::kOptimal);
  EXPECT_FALSE(solver.reused_factorization());
  EXPECT_LE(kkt_residuals(qp, second).max(), kKktTolerance * scale_of(qp, second));
}

TEST(GoldfarbIdnani, StopsAtIterationLimit) {
  const DenseQp qp = testing::random_qp({50, 0, 80}, 11);
  QpSolution s;
  ASSERT_EQ(GoldfarbIdnaniSolver().solve(qp, s), QpStatus::kOptimal);
  ASSERT_GT(s.iterations, 2);
  GoldfarbIdnaniOptions options;
  options.max_iterations = 2;
  GoldfarbIdnaniSolver limited(options);
  EXPECT_EQ(limited.solve(qp, s), QpStatus::kMaxIterations);
  EXPECT_TRUE(std::isnan(s.x[0]));
}

TEST(GoldfarbIdnani, RejectsNaNAndWrongSizes) {
  DenseQp qp = testing::random_qp({5, 1, 2}, 1);
  qp.linear[2] = std::numeric_limits<double>::quiet_NaN();
  GoldfarbIdnaniSolver solver;
  QpSolution s;
  EXPECT_EQ(solver.solve(qp, s), QpStatus::kInvalidInput);
  EXPECT_NE(s.message().find("NaN"), std::string_view::npos);
  qp = testing::random_qp({5, 1, 2}, 1);
  qp.var_upper.resize(4);
  EXPECT_EQ(solver.solve(qp, s), QpStatus::kInvalidInput);
  EXPECT_NE(s.message().find("sizes"), std::string_view::npos);
}

TEST(GoldfarbIdnani, SolveAllocatesNothing) {
  DenseQp qp = testing::random_qp({60, 15, 50}, 9);
  GoldfarbIdnaniSolver solver;
  QpSolution s;
  solver.reserve(60, 15, 50);
  s.resize(60, 15, 50);
  ASSERT_EQ(solver.solve(qp, s), QpStatus::kOptimal);
  qp.hessian(0, 0) += 0.1;  // force a new factorization
  qp.linear *= 1.1;
  robodyn::testing::AllocationCounter counter;
  const QpStatus status = solver.solve(qp, s);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(status, QpStatus::kOptimal);
}

}  // namespace
}  // namespace robodyn::qp
