// The interior-point method and the automatic method choice: closed-form LPs and
// semi-definite QPs, degenerate and badly scaled data, certificates of infeasibility and
// unboundedness (checked by check_primal_infeasibility / check_dual_infeasibility, i.e. by
// the definition of a Farkas ray, not by the solver's own word), a non-convex Hessian.
#include "robodyn/qp/interior_point.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "random_qp.h"
#include "robodyn/qp/auto_solver.h"
#include "robodyn/qp/goldfarb_idnani.h"
#include "robodyn/qp/kkt.h"
#include "robodyn/qp/problem.h"

namespace robodyn::qp {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

void expect_accurate(const SparseQp& qp, const QpSolution& s, double tolerance = 1e-9) {
  const RelativeAccuracy a = relative_accuracy(qp, s);
  EXPECT_LE(a.primal_residual, tolerance);
  EXPECT_LE(a.dual_residual, tolerance);
  EXPECT_LE(a.duality_gap, tolerance);
}

// max x1 + x2 s.t. x1 + 2 x2 ≤ 4, 3 x1 + x2 ≤ 6, x ≥ 0: the vertex (1.6, 1.2), value 2.8,
// duals (0.4, 0.2) on the two rows.
TEST(InteriorPoint, SolvesAnLpToItsVertex) {
  DenseQp qp(2, 0, 2);
  qp.linear << -1, -1;
  qp.ineq_matrix << 1, 2, 3, 1;
  qp.ineq_upper << 4, 6;
  qp.var_lower.setZero();
  QpSolution s;
  InteriorPointSolver solver;
  ASSERT_EQ(solver.solve(qp, s), QpStatus::kOptimal) << s.message();
  EXPECT_NEAR(s.x[0], 1.6, 1e-8);
  EXPECT_NEAR(s.x[1], 1.2, 1e-8);
  EXPECT_NEAR(s.objective, -2.8, 1e-8);
  EXPECT_NEAR(s.ineq_dual[0], 0.4, 1e-8);
  EXPECT_NEAR(s.ineq_dual[1], 0.2, 1e-8);
  expect_accurate(to_sparse(qp), s);
}

// min ½(x1 + x2 − 2)² + x3 s.t. x3 ≥ 1, 0 ≤ x1 ≤ 0.5: H is singular (rank 1); the optimum
// value is ½·0 + 1 = 1 with x1 + x2 = 2, and the active-set method refuses H.
TEST(InteriorPoint, SolvesSemidefiniteQpExactlyWhereActiveSetRefuses) {
  DenseQp qp(3, 0, 0);
  qp.hessian << 1, 1, 0, 1, 1, 0, 0, 0, 0;
  qp.linear << -2, -2, 1;
  qp.var_lower << 0, -kInf, 1;
  qp.var_upper << 0.5, kInf, kInf;
  QpSolution s;
  EXPECT_EQ(GoldfarbIdnaniSolver().solve(qp, s), QpStatus::kNotConvex);
  AutoSolver solver;
  ASSERT_EQ(solver.solve(qp, s), QpStatus::kOptimal) << s.message();
  EXPECT_EQ(solver.last_method(), QpMethod::kInteriorPoint);
  EXPECT_NEAR(s.objective + 2.0, 1.0, 1e-8);  // the constant ½·2² = 2 is not in the QP
  EXPECT_NEAR(s.x[0] + s.x[1], 2.0, 1e-8);
  EXPECT_NEAR(s.x[2], 1.0, 1e-8);
  expect_accurate(to_sparse(qp), s);
}

// A random strictly convex QP solved by both methods: the same unique minimizer.
TEST(InteriorPoint, AgreesWithActiveSetOnStrictlyConvexProblems) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const DenseQp qp = testing::random_qp({40, 8, 50}, seed);
    QpSolution a, b;
    ASSERT_EQ(GoldfarbIdnaniSolver().solve(qp, a), QpStatus::kOptimal);
    ASSERT_EQ(InteriorPointSolver().solve(qp, b), QpStatus::kOptimal) << b.message();
    EXPECT_LE((a.x - b.x).lpNorm<Eigen::Infinity>(), 1e-7) << "seed " << seed;
    EXPECT_NEAR(a.objective, b.objective, 1e-8 * (1 + std::abs(a.objective)));
    expect_accurate(to_sparse(qp), b);
  }
}

// Degenerate data around a known problem: dependent equality rows (copies and a sum), a
// duplicated inequality, an empty row and an empty (free, cost-free) column, a fixed
// variable, and the whole problem rescaled badly (rows by 1e±6, objective by 1e10). The
// solution must not move.
TEST(InteriorPoint, DegenerateAndBadlyScaledDataGiveTheSameSolution) {
  const DenseQp base = testing::random_psd_qp({12, 3, 8}, 6, 3);
  QpSolution reference;
  ASSERT_EQ(InteriorPointSolver().solve(base, reference), QpStatus::kOptimal) << reference.message();
  const int n = 12;
  DenseQp qp(n + 1, 3 + 4, 8 + 2);
  qp.hessian.topLeftCorner(n, n) = 1e10 * base.hessian;
  qp.linear.head(n) = 1e10 * base.linear;
  qp.eq_matrix.topLeftCorner(3, n) = base.eq_matrix;
  qp.eq_rhs.head(3) = base.eq_rhs;
  qp.eq_matrix.row(3).head(n) = 1e6 * base.eq_matrix.row(0);  // a scaled copy
  qp.eq_rhs[3] = 1e6 * base.eq_rhs[0];
  qp.eq_matrix.row(4).head(n) = base.eq_matrix.row(1) + base.eq_matrix.row(2);  // a sum
  qp.eq_rhs[4] = base.eq_rhs[1] + base.eq_rhs[2];
  qp.eq_matrix.row(5).head(n) = base.eq_matrix.row(2);  // an exact copy
  qp.eq_rhs[5] = base.eq_rhs[2];
  qp.eq_rhs[6] = 0.0;  // an empty equality row 0 = 0
  qp.ineq_matrix.topLeftCorner(8, n) = base.ineq_matrix;
  qp.ineq_lower.head(8) = base.ineq_lower;
  qp.ineq_upper.head(8) = base.ineq_upper;
  qp.ineq_matrix.row(8).head(n) = 1e-6 * base.ineq_matrix.row(0);  // a scaled duplicate
  qp.ineq_lower[8] = 1e-6 * base.ineq_lower[0];
  qp.ineq_upper[8] = 1e-6 * base.ineq_upper[0];
  qp.ineq_lower[9] = -1.0;  // an empty row −1 ≤ 0 ≤ 1
  qp.ineq_upper[9] = 1.0;
  qp.var_lower.head(n) = base.var_lower;
  qp.var_upper.head(n) = base.var_upper;
  qp.var_lower[4] = qp.var_upper[4] = reference.x[4];  // fixed at its optimal value
  // variable n: no cost, no row, no bound (free and empty)
  QpSolution s;
  ASSERT_EQ(InteriorPointSolver().solve(qp, s), QpStatus::kOptimal) << s.message();
  EXPECT_LE((s.x.head(n) - reference.x).lpNorm<Eigen::Infinity>(), 1e-6);
  EXPECT_NEAR(s.objective, 1e10 * reference.objective, 1e-8 * 1e10 * (1 + std::abs(reference.objective)));
  expect_accurate(to_sparse(qp), s);
}

// x1 + x2 ≥ 3 with 0 ≤ x ≤ 1 has no solution; y = (−1 on the row, +1 on both upper bounds)
// proves it (Σ y·∇ = 0, support u·y⁺ + l·y⁻ = 1 + 1 − 3 < 0).
TEST(InteriorPoint, CertifiesPrimalInfeasibility) {
  DenseQp qp(2, 0, 1);
  qp.hessian.setIdentity();
  qp.ineq_matrix << 1, 1;
  qp.ineq_lower << 3;
  qp.var_lower.setZero();
  qp.var_upper.setOnes();
  for (QpMethod method : {QpMethod::kInteriorPoint, QpMethod::kActiveSet}) {
    AutoSolver solver({.method = method});
    QpSolution s;
    ASSERT_EQ(solver.solve(qp, s), QpStatus::kInfeasible) << s.message();
    EXPECT_TRUE(std::isnan(s.x[0]));
    const CertificateCheck check = check_primal_infeasibility(to_sparse(qp), s);
    EXPECT_TRUE(check.has_negative_support) << to_string(method);
    EXPECT_LE(check.residual, 1e-8) << to_string(method);
  }
}

// Inconsistent equalities x1 + x2 = 1 and 2x1 + 2x2 = 3 (an LP: the active-set method
// cannot take it, so it is written with a tiny H for it and zero H for the interior point).
TEST(InteriorPoint, CertifiesInconsistentEqualities) {
  DenseQp qp(2, 2, 0);
  qp.eq_matrix << 1, 1, 2, 2;
  qp.eq_rhs << 1, 3;
  QpSolution s;
  InteriorPointSolver solver;
  ASSERT_EQ(solver.solve(qp, s), QpStatus::kInfeasible) << s.message();
  CertificateCheck check = check_primal_infeasibility(to_sparse(qp), s);
  EXPECT_TRUE(check.has_negative_support);
  EXPECT_LE(check.residual, 1e-8);
  qp.hessian.setIdentity();
  ASSERT_EQ(GoldfarbIdnaniSolver().solve(qp, s), QpStatus::kInfeasible) << s.message();
  check = check_primal_infeasibility(to_sparse(qp), s);
  EXPECT_TRUE(check.has_negative_support);
  EXPECT_LE(check.residual, 1e-10);
}

// min −x1 − x2 s.t. x1 − x2 ≤ 1, x2 ≥ 0, and a PSD term ½(x1 − x2)²: unbounded along
// d = (1, 1) (Hd = 0, the row's value stays, gᵀd = −2).
TEST(InteriorPoint, CertifiesUnboundedness) {
  DenseQp qp(2, 0, 1);
  qp.hessian << 1, -1, -1, 1;
  qp.linear << -1, -1;
  qp.ineq_matrix << 1, -1;
  qp.ineq_upper << 1;
  qp.var_lower << -kInf, 0;
  QpSolution s;
  AutoSolver solver;
  ASSERT_EQ(solver.solve(qp, s), QpStatus::kUnbounded) << s.message();
  const CertificateCheck check = check_dual_infeasibility(to_sparse(qp), s);
  EXPECT_TRUE(check.has_negative_support);
  EXPECT_LE(check.residual, 1e-8);
  EXPECT_GT(s.x[0], 0);
  EXPECT_NEAR(s.x[0], s.x[1], 1e-6);
}

TEST(InteriorPoint, RefusesANegativeEigenvalueButNotASemidefiniteHessian) {
  DenseQp qp(3, 0, 0);
  qp.hessian << 2, 0, 0, 0, 1, 0, 0, 0, -0.5;
  qp.var_lower.setConstant(-1);
  qp.var_upper.setConstant(1);
  QpSolution s;
  AutoSolver solver;
  ASSERT_EQ(solver.solve(qp, s), QpStatus::kNotConvex) << s.message();
  EXPECT_NE(s.message().find("negative eigenvalue"), std::string_view::npos) << s.message();
  EXPECT_NE(s.message().find("variable 2"), std::string_view::npos) << s.message();
  qp.hessian(2, 2) = 0.0;  // now PSD: solved
  EXPECT_EQ(solver.solve(qp, s), QpStatus::kOptimal) << s.message();
}

TEST(InteriorPoint, RejectsNaNAndBoundsOfTheWrongInfinity) {
  DenseQp qp(2, 0, 1);
  qp.ineq_matrix << 1, 1;
  qp.ineq_upper << std::numeric_limits<double>::quiet_NaN();
  QpSolution s;
  InteriorPointSolver solver;
  EXPECT_EQ(solver.solve(qp, s), QpStatus::kInvalidInput);
  qp.ineq_upper << -kInf;  // an upper bound of −∞ is not "no bound"
  EXPECT_EQ(solver.solve(qp, s), QpStatus::kInvalidInput);
  EXPECT_EQ(GoldfarbIdnaniSolver().solve(qp, s), QpStatus::kInvalidInput);
}

TEST(InteriorPoint, SolvesRandomSemidefiniteAndLinearProblems) {
  for (int rank : {0, 3, 20}) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      const DenseQp qp = testing::random_psd_qp({30, 5, 40}, rank, seed);
      QpSolution s;
      ASSERT_EQ(InteriorPointSolver().solve(qp, s), QpStatus::kOptimal)
          << "rank " << rank << " seed " << seed << ": " << s.message();
      expect_accurate(to_sparse(qp), s);
    }
  }
}

TEST(InteriorPoint, ThroughTheModellingLayer) {
  ProblemBuilder b;
  Variable x = b.add_variables(2, "x");
  double target = 3.0;
  auto t = b.add_scalar_parameter([&] { return target; });
  b.add_constraint(x >= 0.0);
  b.add_constraint(x(0) + x(1) <= t);
  // An LP: maximize 2 x0 + x1 (no quadratic term at all).
  const Eigen::Vector2d c(-2.0, -1.0);
  b.minimize(dot(c, x));
  Problem problem(std::move(b));
  problem.solve();
  ASSERT_EQ(problem.status(), QpStatus::kOptimal) << problem.message();
  EXPECT_NEAR(problem.value(x)[0], 3.0, 1e-8);
  target = 5.0;  // the parameter reaches the interior-point path too
  problem.solve();
  ASSERT_EQ(problem.status(), QpStatus::kOptimal) << problem.message();
  EXPECT_NEAR(problem.value(x)[0], 5.0, 1e-8);
  EXPECT_NEAR(problem.objective_value(), -10.0, 1e-8);
}

}  // namespace
}  // namespace robodyn::qp
