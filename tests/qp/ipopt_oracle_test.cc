// Independent oracle: the same QPs solved by Ipopt (coinor-libipopt-dev, an interior-point
// NLP solver nobody here wrote) must agree with the Goldfarb–Idnani solution to 1e-6.
#include <gtest/gtest.h>

#include <cmath>

#include "atlas_like_qp.h"
#include "ipopt_qp.h"
#include "random_qp.h"
#include "robodyn/qp/goldfarb_idnani.h"
#include "robodyn/qp/interior_point.h"
#include "robodyn/qp/qps_reader.h"

namespace robodyn::qp {
namespace {
using testing::solve_with_ipopt;

void expect_agreement(const DenseQp& qp, const char* what) {
  QpSolution s;
  GoldfarbIdnaniSolver solver;
  ASSERT_EQ(solver.solve(qp, s), QpStatus::kOptimal) << what << ": " << s.message();
  const auto ipopt = solve_with_ipopt(qp);
  ASSERT_EQ(ipopt->status, Ipopt::SUCCESS) << what;
  if (std::string(what) == "atlas") {
    // cond(H) ≈ 1e12 here: one direction of each contact's four ρ is held only by the
    // 1e-8‖ρ‖² term, so ρ itself is not determined to 1e-6 by any solver. Compare what the
    // controller uses, as the reference measurement did: v̇ and the contact forces B ρ_i
    // (scaled by their 1e-3 cost weight).
    const Eigen::VectorXd dx = s.x - ipopt->x;
    EXPECT_LE(dx.head(36).lpNorm<Eigen::Infinity>(), 1e-6 * (1.0 + s.x.head(36).lpNorm<Eigen::Infinity>()));
    bench::AtlasLikeModel model(1);
    for (int c = 0; c < 12; ++c) {
      const Eigen::Vector3d df = model.friction_basis * dx.segment(36 + 4 * c, 4);
      EXPECT_LE(1e-3 * df.lpNorm<Eigen::Infinity>(), 1e-6) << "contact " << c;
    }
    return;
  }
  const double scale = 1.0 + s.x.lpNorm<Eigen::Infinity>();
  EXPECT_LE((s.x - ipopt->x).lpNorm<Eigen::Infinity>(), 1e-6 * scale) << what;
  EXPECT_NEAR(s.objective, qp.objective(ipopt->x), 1e-6 * (1.0 + std::abs(s.objective))) << what;
  const int me = qp.num_equalities();
  Eigen::VectorXd y(me + qp.num_inequalities());
  y << s.eq_dual, s.ineq_dual;
  const double dual_scale = 1.0 + y.lpNorm<Eigen::Infinity>() + s.var_dual.lpNorm<Eigen::Infinity>();
  EXPECT_LE((y - ipopt->constraint_dual).lpNorm<Eigen::Infinity>(), 1e-6 * dual_scale) << what;
  EXPECT_LE((s.var_dual - ipopt->bound_dual).lpNorm<Eigen::Infinity>(), 1e-6 * dual_scale) << what;
}

TEST(IpoptOracle, RandomQpsAgree) {
  for (testing::RandomQpSizes sizes : {testing::RandomQpSizes{5, 1, 4}, testing::RandomQpSizes{20, 5, 30},
                                       testing::RandomQpSizes{60, 10, 70}, testing::RandomQpSizes{120, 20, 100}}) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      expect_agreement(testing::random_qp(sizes, seed), ("n = " + std::to_string(sizes.n)).c_str());
    }
  }
}

// Semi-definite (rank < n) and linear (rank 0) problems through the interior-point method:
// the minimizer need not be unique, so the objectives are compared (and the accuracy
// contract checked on our side); n from 5 to 300, plus the strictly convex case.
TEST(IpoptOracle, SemidefiniteAndLinearProblemsAgreeInObjective) {
  struct Case { testing::RandomQpSizes sizes; int rank; };
  for (const Case& c : {Case{{5, 1, 4}, 2}, Case{{40, 6, 50}, 0}, Case{{80, 10, 60}, 30},
                        Case{{150, 20, 120}, 149}, Case{{300, 30, 200}, 60}}) {
    for (unsigned seed = 1; seed <= 2; ++seed) {
      const DenseQp qp = testing::random_psd_qp(c.sizes, c.rank, seed);
      QpSolution s;
      InteriorPointSolver solver;
      const std::string what = "n = " + std::to_string(c.sizes.n) + ", rank " + std::to_string(c.rank);
      ASSERT_EQ(solver.solve(qp, s), QpStatus::kOptimal) << what << ": " << s.message();
      EXPECT_LE(relative_accuracy(to_sparse(qp), s).max(), 1e-9) << what;
      const auto ipopt = solve_with_ipopt(qp);
      ASSERT_EQ(ipopt->status, Ipopt::SUCCESS) << what;
      const double f_ipopt = qp.objective(ipopt->x);
      EXPECT_NEAR(s.objective, f_ipopt, 1e-6 * (1.0 + std::abs(f_ipopt))) << what;
    }
  }
}

TEST(IpoptOracle, HockSchittkowskiFilesAgree) {
  for (const char* file : {"hs21.qps", "hs35.qps", "hs76.qps"}) {
    expect_agreement(read_qps(std::string(ROBODYN_QP_TEST_DATA) + "/" + file).dense(), file);
  }
}

TEST(IpoptOracle, AtlasLikeBalancingQpAgrees) {
  bench::AtlasLikeModel model(1);
  bench::AtlasLikeQp qp = bench::build_atlas_like_qp(model);
  for (int step = 0; step < 200; ++step) model.step();
  qp.problem.update();
  expect_agreement(qp.problem.qp(), "atlas");
}

}  // namespace
}  // namespace robodyn::qp
