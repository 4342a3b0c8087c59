// The modelling layer: lazily evaluated parameters, expression operators, constraint
// classification, presolve with dual recovery, zero allocation per re-solve.
#include "robodyn/qp/problem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "allocation_counter.h"
#include "random_qp.h"
#include "robodyn/common/error.h"
#include "robodyn/qp/kkt.h"

namespace robodyn::qp {
namespace {

// min ‖x − t‖² s.t. x ≥ 0 has x = max(t, 0), for each value of the parameter t.
TEST(Problem, ProjectionWithVectorParameter) {
  Eigen::VectorXd target(3);
  int evaluations = 0;
  ProblemBuilder b;
  Variable x = b.add_variables(3, "x");
  auto t = b.add_vector_parameter(3, [&](Eigen::Ref<Eigen::VectorXd> out) {
    ++evaluations;
    out = target;
  });
  b.minimize(squared_norm(x - t));
  const ConstraintId nonnegative = b.add_constraint(x >= 0.0);
  Problem problem(std::move(b));
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  for (int k = 1; k <= 10; ++k) {
    for (int i = 0; i < 3; ++i) target[i] = normal(rng);
    problem.solve();
    ASSERT_EQ(problem.status(), QpStatus::kOptimal) << problem.message();
    EXPECT_EQ(evaluations, k);  // once per solve
    EXPECT_LE((problem.value(x) - target.cwiseMax(0.0)).lpNorm<Eigen::Infinity>(), 1e-14);
    // Stationarity 2(x − t) + y = 0 with y ≤ 0 on the active lower bounds.
    EXPECT_LE((problem.dual(nonnegative) - 2.0 * target.cwiseMin(0.0)).lpNorm<Eigen::Infinity>(), 1e-13);
    EXPECT_NEAR(problem.objective_value(), (target.cwiseMin(0.0)).squaredNorm(), 1e-13);
  }
  EXPECT_EQ(problem.qp().num_inequalities(), 0);  // x ≥ 0 became native bounds
}

TEST(Problem, ParametersAreEvaluatedLazilyAtMostOncePerSolve) {
  int shared_calls = 0, unused_calls = 0;
  ProblemBuilder b;
  Variable x = b.add_variables(2);
  auto w = b.add_scalar_parameter([&] { ++shared_calls; return 2.0; });
  auto unused = b.add_scalar_parameter([&] { ++unused_calls; return 1.0; });
  b.minimize(w * squared_norm(x) + dot(Eigen::VectorXd::Ones(2), x));
  b.add_constraint(w * x(0) + x(1) <= w);
  b.add_constraint(x(1) >= -w);
  Problem problem(std::move(b));
  problem.solve();
  ASSERT_EQ(problem.status(), QpStatus::kOptimal) << problem.message();
  EXPECT_EQ(shared_calls, 1);
  EXPECT_EQ(w.value(), 2.0);  // reading it again does not re-evaluate
  EXPECT_EQ(shared_calls, 1);
  problem.solve();
  EXPECT_EQ(shared_calls, 2);
  EXPECT_EQ(unused_calls, 0);
  EXPECT_EQ(unused.value(), 1.0);
  EXPECT_EQ(unused_calls, 1);
}

TEST(Problem, ConstantHessianIsFactoredOnce) {
  double shift = 0.0;
  ProblemBuilder b;
  Variable x = b.add_variables(4);
  auto s = b.add_scalar_parameter([&] { return shift; });
  Eigen::MatrixXd m = Eigen::MatrixXd::Random(4, 4);
  b.minimize(squared_norm(m * x) + squared_norm(x) + dot(Eigen::VectorXd::Ones(4), x) * s);
  b.add_constraint(range(-1.0, x, 1.0));
  Problem problem(std::move(b));
  auto& solver = dynamic_cast<AutoSolver&>(problem.solver()).active_set();
  problem.solve();
  EXPECT_FALSE(solver.reused_factorization());
  shift = 3.0;
  problem.solve();
  ASSERT_EQ(problem.status(), QpStatus::kOptimal);
  EXPECT_TRUE(solver.reused_factorization());
}

// The same random QP written through the modelling layer (matrix parameters for every
// piece of data) and solved directly must give the same solution.
TEST(Problem, MatchesDirectSolveOfTheSameData) {
  DenseQp qp = testing::random_qp({25, 6, 30}, 17);
  // H = MᵀM/… is PD; write ½xᵀHx as ½‖Lᵀx‖² with H = LLᵀ.
  const Eigen::MatrixXd l_t = qp.hessian.llt().matrixL().transpose();
  ProblemBuilder b;
  Variable x = b.add_variables(25);
  auto chol = b.add_matrix_parameter(25, 25, [&](Eigen::Ref<Eigen::MatrixXd> out) { out = l_t; });
  auto g = b.add_vector_parameter(25, [&](Eigen::Ref<Eigen::VectorXd> out) { out = qp.linear; });
  auto a_eq = b.add_matrix_parameter(6, 25, [&](Eigen::Ref<Eigen::MatrixXd> out) { out = qp.eq_matrix; });
  auto b_eq = b.add_vector_parameter(6, [&](Eigen::Ref<Eigen::VectorXd> out) { out = qp.eq_rhs; });
  auto a = b.add_matrix_parameter(30, 25, [&](Eigen::Ref<Eigen::MatrixXd> out) { out = qp.ineq_matrix; });
  auto lo = b.add_vector_parameter(30, [&](Eigen::Ref<Eigen::VectorXd> out) { out = qp.ineq_lower; });
  auto up = b.add_vector_parameter(30, [&](Eigen::Ref<Eigen::VectorXd> out) { out = qp.ineq_upper; });
  b.minimize(0.5 * squared_norm(chol * x) + dot(g, x));
  b.add_constraint(a_eq * x == b_eq);
  b.add_constraint(range(lo, a * x, up));
  b.add_constraint(range(Coefficient(qp.var_lower), x, Coefficient(qp.var_upper)));
  Problem problem(std::move(b));
  QpSolution direct;
  ASSERT_EQ(GoldfarbIdnaniSolver().solve(qp, direct), QpStatus::kOptimal);
  problem.solve();
  ASSERT_EQ(problem.status(), QpStatus::kOptimal) << problem.message();
  // Same data up to the rounding of H = (Lᵀ)ᵀLᵀ; cond(H) ≈ 50 → 1e-10 on x.
  EXPECT_LE((problem.value(x) - direct.x).lpNorm<Eigen::Infinity>(), 1e-10);
  EXPECT_NEAR(problem.objective_value(), direct.objective, 1e-9);
}

// x(0) == p and x(1:3) == q are substituted by presolve; the answers (primal and duals)
// must equal those without presolve, and the full-space KKT certificate must hold.
TEST(Problem, PresolveSubstitutesFixedVariablesAndRecoversDuals) {
  auto build = [](bool presolve, double& p, Eigen::Vector2d& q, ConstraintId& fix) {
    ProblemBuilder b;
    Variable x = b.add_variables(5, "x");
    auto pp = b.add_scalar_parameter([&p] { return p; });
    auto qq = b.add_vector_parameter(2, [&q](Eigen::Ref<Eigen::VectorXd> out) { out = q; });
    Eigen::MatrixXd m(3, 5);
    m << 1, 2, 0, 1, -1, 0, 1, 1, 3, 1, 2, 0, -1, 1, 1;
    b.minimize(squared_norm(m * x - Eigen::VectorXd::Ones(3)) + 0.1 * squared_norm(x));
    fix = b.add_constraint(2.0 * x(0) == pp);
    b.add_constraint(x.segment(1, 2) == qq);
    b.add_constraint(x(3) + x(4) + x(0) == 1.0);
    b.add_constraint(x(3) - x(1) <= 0.5);
    b.add_constraint(x >= -3.0);
    ProblemOptions options;
    options.presolve = presolve;
    return std::make_pair(Problem(std::move(b), options), x);
  };
  double p = 0.4;
  Eigen::Vector2d q(0.3, -0.2);
  ConstraintId fix_on, fix_off;
  auto [with, x] = build(true, p, q, fix_on);
  auto [without, x2] = build(false, p, q, fix_off);
  EXPECT_EQ(with.num_fixed_variables(), 3);
  EXPECT_EQ(with.solver_qp().num_variables(), 2);
  EXPECT_EQ(with.solver_qp().num_equalities(), 1);
  for (double value : {0.4, -1.0, 2.5}) {
    p = value;
    with.solve();
    without.solve();
    ASSERT_EQ(with.status(), QpStatus::kOptimal) << with.message();
    ASSERT_EQ(without.status(), QpStatus::kOptimal) << without.message();
    // Both are the unique minimizer of a strictly convex QP; the two factorizations differ
    // only by rounding (data O(1), cond ≈ 1e2).
    EXPECT_LE((with.solution().x - without.solution().x).lpNorm<Eigen::Infinity>(), 1e-12);
    EXPECT_LE((with.solution().eq_dual - without.solution().eq_dual).lpNorm<Eigen::Infinity>(), 1e-11);
    EXPECT_NEAR(with.dual(fix_on)[0], without.dual(fix_off)[0], 1e-11);
    EXPECT_LE(kkt_residuals(with.qp(), with.solution()).max(), 1e-12);
    EXPECT_NEAR(with.value(x)[0], p / 2.0, 1e-15);
  }
}

TEST(Problem, DualSignsFollowTheConvention) {
  double pull = 2.0;
  ProblemBuilder b;
  Variable x = b.add_variable();
  Variable y = b.add_variable();
  auto target = b.add_scalar_parameter([&] { return pull; });
  b.minimize(squared_norm(x - target) + squared_norm(y - target));
  const ConstraintId upper = b.add_constraint(x + 0.0 * y <= 1.0);  // general row
  const ConstraintId lower = b.add_constraint(y >= -1.0);          // bound
  Problem problem(std::move(b));
  problem.solve();
  ASSERT_EQ(problem.status(), QpStatus::kOptimal);
  EXPECT_NEAR(problem.value(x)[0], 1.0, 1e-14);
  EXPECT_NEAR(problem.dual(upper)[0], 2.0, 1e-13);  // 2(x − 2) + y = 0 → y = 2 ≥ 0
  EXPECT_EQ(problem.dual(lower)[0], 0.0);
  pull = -2.0;
  problem.solve();
  EXPECT_NEAR(problem.value(y)[0], -1.0, 1e-14);
  EXPECT_NEAR(problem.dual(lower)[0], -2.0, 1e-13);  // 2(y + 2) + y = 0 → y = −2 ≤ 0
  EXPECT_EQ(problem.dual(upper)[0], 0.0);
}

TEST(Problem, QuadraticFormAndLinearTerms) {
  // min xᵀQx + cᵀx + 3 has x = −(Q + Qᵀ)⁻¹ c; Q is not symmetric on purpose.
  Eigen::Matrix2d q;
  q << 2, 1, 0, 3;
  const Eigen::Vector2d c(1, -4);
  ProblemBuilder b;
  Variable x = b.add_variables(2);
  QuadraticExpr objective = quadratic_form(x, Eigen::MatrixXd(q)) + dot(Eigen::VectorXd(c), x);
  objective += 3.0;
  b.minimize(objective);
  Problem problem(std::move(b));
  problem.solve();
  ASSERT_EQ(problem.status(), QpStatus::kOptimal) << problem.message();
  const Eigen::Vector2d expected = -(q + q.transpose()).inverse() * c;
  EXPECT_LE((problem.value(x) - expected).lpNorm<Eigen::Infinity>(), 1e-14);
  EXPECT_NEAR(problem.objective_value(), expected.dot(q * expected) + c.dot(expected) + 3.0, 1e-13);
}

TEST(Problem, InfeasibleModelsGiveNaNAndAMessage) {
  double fix = 5.0;
  ProblemBuilder b;
  Variable x = b.add_variables(2);
  auto p = b.add_scalar_parameter([&] { return fix; });
  b.minimize(squared_norm(x));
  const ConstraintId c = b.add_constraint(x(0) == p);
  b.add_constraint(x <= 1.0);
  Problem problem(std::move(b));
  problem.solve();  // presolve sees x0 = 5 > 1
  EXPECT_EQ(problem.status(), QpStatus::kInfeasible);
  EXPECT_NE(problem.message().find("variable 0"), std::string_view::npos) << problem.message();
  EXPECT_TRUE(std::isnan(problem.value(x)[1]));
  EXPECT_TRUE(std::isnan(problem.dual(c)[0]));
  fix = 0.5;
  problem.solve();
  EXPECT_EQ(problem.status(), QpStatus::kOptimal);
  EXPECT_NEAR(problem.value(x)[0], 0.5, 1e-15);
}

// A variable fixed twice: the second row stays in the solver's problem (as an all-zero row
// after substitution) and is checked for consistency there.
TEST(Problem, VariableFixedTwice) {
  double second = 1.0;
  ProblemBuilder b;
  Variable x = b.add_variables(2);
  auto p = b.add_scalar_parameter([&] { return second; });
  b.minimize(squared_norm(x));
  b.add_constraint(x(0) == 1.0);
  b.add_constraint(x(0) == p);
  Problem problem(std::move(b));
  EXPECT_EQ(problem.num_fixed_variables(), 1);
  problem.solve();
  ASSERT_EQ(problem.status(), QpStatus::kOptimal) << problem.message();
  EXPECT_EQ(problem.value(x)[0], 1.0);
  EXPECT_LE(kkt_residuals(problem.qp(), problem.solution()).max(), 1e-14);
  second = 2.0;
  problem.solve();
  EXPECT_EQ(problem.status(), QpStatus::kInfeasible) << problem.message();
}

TEST(Problem, BuildErrorsSayWhatIsWrong) {
  ProblemBuilder b;
  Variable x = b.add_variables(3);
  Eigen::MatrixXd m(2, 4);
  try {
    b.add_constraint(m * x == 0.0);
    FAIL() << "expected robodyn::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("2x4"), std::string::npos) << e.what();
  }
  EXPECT_THROW(x(3), Error);
  EXPECT_THROW(b.add_constraint(x == Eigen::VectorXd::Ones(2)), Error);
  ProblemBuilder empty;
  EXPECT_THROW(Problem(std::move(empty)), Error);
}

// Another backend plugs in through QpSolver: here a wrapper that counts its calls and
// delegates, standing in for e.g. an OSQP adapter.
class CountingSolver final : public QpSolver {
 public:
  void reserve(int n, int me, int mi) override {
    reserved_n = n;
    inner_.reserve(n, me, mi);
  }
  QpStatus solve(const DenseQp& qp, QpSolution& solution) override {
    ++calls;
    return inner_.solve(qp, solution);
  }
  void forget_warm_start() override { inner_.forget_warm_start(); }
  std::string_view name() const override { return "counting"; }
  int calls = 0, reserved_n = -1;

 private:
  GoldfarbIdnaniSolver inner_;
};

TEST(Problem, AcceptsAnotherSolverBackend) {
  ProblemBuilder b;
  Variable x = b.add_variables(3);
  b.minimize(squared_norm(x - Eigen::VectorXd::Constant(3, 2.0)));
  b.add_constraint(x(0) == 1.0);  // presolved: the backend sees 2 variables
  b.add_constraint(x <= 1.5);
  Problem problem(std::move(b));
  auto backend = std::make_unique<CountingSolver>();
  CountingSolver* counting = backend.get();
  problem.set_solver(std::move(backend));
  EXPECT_EQ(counting->reserved_n, 2);
  problem.solve();
  problem.solve();
  ASSERT_EQ(problem.status(), QpStatus::kOptimal) << problem.message();
  EXPECT_EQ(counting->calls, 2);
  EXPECT_EQ(problem.solver().name(), "counting");
  EXPECT_NEAR(problem.value(x)[0], 1.0, 1e-15);
  EXPECT_NEAR(problem.value(x)[2], 1.5, 1e-15);
}

TEST(Problem, ResolveAllocatesNothing) {
  DenseQp data = testing::random_qp({30, 4, 20}, 23);
  const Eigen::MatrixXd l_t = data.hessian.llt().matrixL().transpose();
  double drift = 0.0;
  ProblemBuilder b;
  Variable x = b.add_variables(30);
  auto chol = b.add_matrix_parameter(30, 30, [&](Eigen::Ref<Eigen::MatrixXd> out) {
    out = l_t;
    out(0, 0) += drift;
  });
  auto g = b.add_vector_parameter(30, [&](Eigen::Ref<Eigen::VectorXd> out) {
    out = data.linear;
    out.array() += drift;
  });
  auto w = b.add_scalar_parameter([&] { return 1.0 + drift; });
  b.minimize(w * squared_norm(chol * x) + dot(g, x) + 0.01 * squared_norm(x.segment(3, 5)));
  b.add_constraint(Coefficient(Eigen::MatrixXd(data.eq_matrix)) * x == Eigen::VectorXd(data.eq_rhs));
  b.add_constraint(x(7) == w);
  b.add_constraint(range(Eigen::VectorXd(data.ineq_lower), Eigen::MatrixXd(data.ineq_matrix) * x,
                         Eigen::VectorXd(data.ineq_upper)));
  b.add_constraint(x >= -2.0 * w);
  Problem problem(std::move(b));
  problem.solve();
  ASSERT_EQ(problem.status(), QpStatus::kOptimal) << problem.message();
  for (int k = 1; k <= 3; ++k) {
    drift = 1e-3 * k;
    robodyn::testing::AllocationCounter counter;
    problem.solve();
    EXPECT_EQ(counter.count(), 0u);
    ASSERT_EQ(problem.status(), QpStatus::kOptimal) << problem.message();
  }
  EXPECT_EQ(problem.num_fixed_variables(), 1);
  EXPECT_LE(kkt_residuals(problem.qp(), problem.solution()).max(), 1e-9);
}

}  // namespace
}  // namespace robodyn::qp
