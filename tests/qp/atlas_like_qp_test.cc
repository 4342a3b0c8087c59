// The Atlas-shaped balancing QP of the benchmark (benchmarks/qp/atlas_like_qp.h) as a test:
// every configuration (cold/warm × presolve on/off) must give the same certified solution
// at each 2 ms step, with no heap allocation per re-solve.
#include "atlas_like_qp.h"

#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "robodyn/qp/kkt.h"

namespace robodyn::qp {
namespace {

TEST(AtlasLikeQp, HasTheQpControlShape) {
  bench::AtlasLikeModel model(1);
  bench::AtlasLikeQp qp = bench::build_atlas_like_qp(model);
  qp.problem.solve();
  ASSERT_EQ(qp.problem.status(), QpStatus::kOptimal) << qp.problem.message();
  EXPECT_EQ(qp.problem.qp().num_variables(), 84);
  EXPECT_EQ(qp.problem.qp().num_equalities(), 39);
  EXPECT_EQ(qp.problem.qp().num_inequalities(), 0);  // the 48 ρ ranges are native bounds
  EXPECT_EQ(qp.problem.num_fixed_variables(), 21);
  EXPECT_EQ(qp.problem.solver_qp().num_variables(), 63);
  EXPECT_EQ(qp.problem.solver_qp().num_equalities(), 18);
  // The contact forces carry the robot's weight: Σ f_z = m g (the linear z dynamics row).
  const Eigen::VectorXd rho = qp.problem.value(qp.rho);
  EXPECT_GT(rho.minCoeff(), -1e-12);
  EXPECT_NEAR((model.contact_wrench.row(5) * rho)(0) - model.centroidal.row(5) * qp.problem.value(qp.vdot),
              model.total_mass * 9.81 + model.centroidal_bias[5], 1e-6);
}

TEST(AtlasLikeQp, AllConfigurationsAgreeAndCertifyOverManySteps) {
  bench::AtlasLikeModel model(2);
  std::vector<bench::AtlasLikeQp> qps;
  for (bool presolve : {false, true}) {
    for (bool warm : {false, true}) {
      ProblemOptions options;
      options.presolve = presolve;
      options.solver.warm_start = warm;
      qps.push_back(bench::build_atlas_like_qp(model, options));
    }
  }
  int steps_with_active_bounds = 0;
  std::vector<long> iterations(qps.size(), 0);
  for (int step = 0; step < 300; ++step) {
    model.step();
    for (std::size_t k = 0; k < qps.size(); ++k) {
      auto& qp = qps[k];
      qp.problem.solve();
      iterations[k] += qp.problem.iterations();
      ASSERT_EQ(qp.problem.status(), QpStatus::kOptimal) << "step " << step << ": " << qp.problem.message();
      // The benchmark's acceptance level; the data reach 1e4 (m² in H), so this is ~1e-13
      // relative.
      ASSERT_LE(kkt_residuals(qp.problem.qp(), qp.problem.solution()).max(), 1e-9) << "step " << step;
    }
    const Eigen::VectorXd reference = qps[0].problem.solution().x;
    for (std::size_t k = 1; k < qps.size(); ++k) {
      // Unique minimizer (H ≻ 0); different factorization paths agree to rounding times
      // cond(H) ~ 1e6 (weights 1e-8 … 1e4).
      EXPECT_LE((qps[k].problem.solution().x - reference).lpNorm<Eigen::Infinity>(), 1e-7) << "step " << step;
    }
    const auto y = qps[3].problem.solution().var_dual.tail(48);
    if ((y.array() != 0.0).any()) ++steps_with_active_bounds;
  }
  EXPECT_GT(steps_with_active_bounds, 10);  // the friction-cone bounds do matter
  // The hot start must pay off: from the previous active set, the drifting problem needs
  // (far) fewer active-set changes than from scratch (order: cold, warm per presolve mode).
  EXPECT_LT(4 * iterations[1], iterations[0]);
  EXPECT_LT(4 * iterations[3], iterations[2]);
}

TEST(AtlasLikeQp, WarmPresolvedResolveAllocatesNothing) {
  bench::AtlasLikeModel model(3);
  bench::AtlasLikeQp qp = bench::build_atlas_like_qp(model);
  qp.problem.solve();
  for (int step = 0; step < 5; ++step) {
    model.step();
    robodyn::testing::AllocationCounter counter;
    qp.problem.solve();
    EXPECT_EQ(counter.count(), 0u);
    ASSERT_EQ(qp.problem.status(), QpStatus::kOptimal);
  }
}

}  // namespace
}  // namespace robodyn::qp
