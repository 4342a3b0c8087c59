// robodyn-bench's comparison table: pairing of BM_robodyn_X with BM_pinocchio_X and
// BM_mujoco_X, medians, ratios and the rows without a MuJoCo counterpart.
#include "comparison_table.h"

#include <gtest/gtest.h>

namespace robodyn::bench {
namespace {

TEST(ComparisonTable, MedianOfIterationRunsWithoutAggregates) {
  ComparisonTable t;
  t.add("BM_mujoco_mass_matrix", "", 5.0);
  EXPECT_EQ(t.median("mujoco", "mass_matrix"), 5.0);  // a single measurement is its median
  t.add("BM_mujoco_mass_matrix", "", 9.0);
  t.add("BM_mujoco_mass_matrix", "", 6.0);
  EXPECT_EQ(t.median("mujoco", "mass_matrix"), 6.0);
  t.add("BM_mujoco_mass_matrix", "", 8.0);
  EXPECT_EQ(t.median("mujoco", "mass_matrix"), 7.0);  // even count: mean of the middle two
  EXPECT_FALSE(t.median("robodyn", "mass_matrix"));
}

TEST(ComparisonTable, MedianAggregateWinsOverIterationRuns) {
  ComparisonTable t;
  t.add("BM_robodyn_inverse_dynamics", "", 1.0);
  t.add("BM_robodyn_inverse_dynamics", "mean", 100.0);  // ignored
  t.add("BM_robodyn_inverse_dynamics", "median", 2.5);
  t.add("BM_robodyn_inverse_dynamics", "", 9.0);
  EXPECT_EQ(t.median("robodyn", "inverse_dynamics"), 2.5);
}

TEST(ComparisonTable, IgnoresOtherBenchmarks) {
  ComparisonTable t;
  t.add("BM_kdl_mass_matrix", "", 1.0);
  t.add("BM_robodyn_", "", 1.0);
  EXPECT_TRUE(t.empty());
}

TEST(ComparisonTable, RowsInPaperOrderWithRatios) {
  ComparisonTable t;
  t.add("BM_mujoco_foot_jacobian", "", 4.0);
  t.add("BM_robodyn_zeta_extra", "", 1.0);
  t.add("BM_robodyn_mass_matrix", "", 2.0);
  t.add("BM_mujoco_mass_matrix", "", 5.0);
  t.add("BM_robodyn_forward_dynamics_aba", "", 6.0);
  t.add("BM_mujoco_forward_dynamics_cholesky", "", 8.0);
  t.add("BM_robodyn_momentum_matrix", "", 2.0);
  EXPECT_EQ(t.algorithms(), (std::vector<std::string>{"mass_matrix", "forward_dynamics_cholesky",
                                                      "forward_dynamics_aba", "momentum_matrix",
                                                      "foot_jacobian", "zeta_extra"}));
  const std::string text = t.format("title");
  auto row = [&](const std::string& name) {
    const auto start = text.find("\n" + name + " ");
    EXPECT_NE(start, std::string::npos) << name << " missing in\n" << text;
    return text.substr(start + 1, text.find('\n', start + 1) - start - 1);
  };
  EXPECT_NE(row("mass_matrix").find("2.00"), std::string::npos) << text;
  EXPECT_NE(row("mass_matrix").find("5.00"), std::string::npos) << text;
  EXPECT_NE(row("mass_matrix").find("0.400"), std::string::npos) << text;
  // ABA is compared with MuJoCo's only forward dynamics, and says so.
  EXPECT_NE(row("forward_dynamics_aba").find("0.750"), std::string::npos) << text;
  EXPECT_NE(row("forward_dynamics_aba").find("no ABA"), std::string::npos) << text;
  EXPECT_NE(row("momentum_matrix").find("no momentum matrix"), std::string::npos) << text;
  EXPECT_EQ(text.rfind("title\n", 0), 0u);
}

TEST(ComparisonTable, PinocchioColumnAndRatio) {
  ComparisonTable t;
  t.add("BM_robodyn_aba_derivatives", "", 3.0);
  t.add("BM_pinocchio_aba_derivatives", "", 4.0);
  t.add("BM_robodyn_foot_jacobian", "", 0.5);
  t.add("BM_pinocchio_foot_jacobian", "", 1.0);
  t.add("BM_mujoco_foot_jacobian", "", 2.0);
  EXPECT_EQ(t.median("pinocchio", "aba_derivatives"), 4.0);
  EXPECT_EQ(t.algorithms(), (std::vector<std::string>{"foot_jacobian", "aba_derivatives"}));
  const std::string text = t.format("title");
  EXPECT_NE(text.find("robodyn/pinocchio"), std::string::npos) << text;
  const auto line = [&](const std::string& name) {
    const auto start = text.find("\n" + name + " ");
    return text.substr(start + 1, text.find('\n', start + 1) - start - 1);
  };
  // foot_jacobian: 0.50, 1.00, 2.00, then robodyn/pinocchio 0.500 before robodyn/mujoco 0.250.
  const std::string foot = line("foot_jacobian");
  EXPECT_LT(foot.find("1.00"), foot.find("2.00")) << foot;
  EXPECT_LT(foot.find("0.500"), foot.find("0.250")) << foot;
  // aba_derivatives has no MuJoCo row: its robodyn/mujoco ratio is "-".
  const std::string aba = line("aba_derivatives");
  EXPECT_NE(aba.find("0.750"), std::string::npos) << aba;
  EXPECT_EQ(aba.back(), '-') << aba;
}

}  // namespace
}  // namespace robodyn::bench
