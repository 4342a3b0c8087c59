// The balancing runs of `robodyn balance` (run_balance, in-process, Atlas): the QP controller
// against the PD hold on the same scene, so that each test can fail — a push the PD hold does
// not survive but the QP controller does, a CoM sway the PD hold (which ignores the target)
// cannot track but the QP controller does, and a push nothing survives: the run completes and
// reports the fall, it does not diverge.
#include <gtest/gtest.h>

#include <utility>

#include "models_dir.h"
#include "robodyn/scenarios/balance_run.h"

namespace robodyn::scenarios {
namespace {

nlohmann::json run(const std::string& controller, double push, const Vec3<double>& direction, double duration = 4.0) {
  BalanceRunOptions o;
  o.urdf = std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf";
  o.controller = controller;
  o.duration = duration;
  o.push = push;
  o.push_direction = direction;
  o.push_time = 1.0;
  o.push_duration = 0.1;
  o.quiet = true;
  o.realtime = 0.0;
  return run_balance(o);
}

bool stands(const nlohmann::json& d) { return d["status"] == "completed" && d["standing"] == true; }

struct PushCase {
  const char* name;
  Vec3<double> direction;
  double push;  // [N]: above the PD hold's largest survived push, below the QP's (docs/control.md)
};

class PushBeyondThePdHold : public ::testing::TestWithParam<PushCase> {};

TEST_P(PushBeyondThePdHold, QpStandsWherePdHoldFalls) {
  const PushCase& c = GetParam();
  const nlohmann::json pd = run("pd-hold", c.push, c.direction);
  const nlohmann::json qp = run("qp", c.push, c.direction);
  EXPECT_FALSE(stands(pd)) << c.name << " pd-hold: " << pd["status"] << " standing " << pd["standing"];
  EXPECT_TRUE(stands(qp)) << c.name << " qp: " << qp["status"] << " standing " << qp["standing"] << " "
                          << qp["message"];
  EXPECT_EQ(qp["controller_fallbacks"], 0);
  EXPECT_LT(qp["max_foot_slip"].get<double>(), 0.1) << c.name;  // ~5 cm at 700 N forward
}

INSTANTIATE_TEST_SUITE_P(Directions, PushBeyondThePdHold,
                         // ±x only: sideways the QP controller does not yet beat the PD
                         // hold (docs/control.md, the push ladder).
                         ::testing::Values(PushCase{"forward", Vec3<double>::UnitX(), 700.0},
                                           PushCase{"backward", -Vec3<double>::UnitX(), 700.0}),
                         [](const auto& info) { return std::string(info.param.name); });

// (The PD hold at 4000 N still ends in a dynamics error before the fall is detected: its
// stiff gains blow the arms up within 60 ms; that is not the QP controller's case.)
TEST(BalanceFall, APushNothingSurvivesCompletesWithStandingFalse) {
  for (const auto& [controller, push] : {std::pair<const char*, double>{"qp", 4000.0}, {"qp", 2000.0}, {"pd-hold", 2000.0}}) {
    const nlohmann::json d = run(controller, push, Vec3<double>(1, 1, 0).normalized(), 3.0);
    EXPECT_EQ(d["status"], "completed") << controller << " " << push << ": " << d["message"];
    EXPECT_EQ(d["standing"], false) << controller << " " << push;
    EXPECT_TRUE(d["fell_at"].is_number()) << controller << " " << push;
    EXPECT_DOUBLE_EQ(d["final_time"].get<double>(), 3.0) << controller << " " << push;
  }
}

TEST(BalanceSway, QpTracksALateralCoMSwayWithinMillimetres) {
  auto sway = [](const std::string& controller) {
    BalanceRunOptions o;
    o.urdf = std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf";
    o.controller = controller;
    o.duration = 5.0;
    o.com_sway = 0.02;
    o.com_sway_frequency = 0.5;
    o.com_sway_axis = 'y';
    o.quiet = true;
    o.realtime = 0.0;
    return run_balance(o);
  };
  const nlohmann::json qp = sway("qp"), pd = sway("pd-hold");
  ASSERT_TRUE(stands(qp)) << qp["message"];
  ASSERT_TRUE(stands(pd)) << pd["message"];
  const double bound = 0.006;  // [m]
  EXPECT_LT(qp["com_tracking_error"]["max"].get<double>(), bound);
  EXPECT_GT(pd["com_tracking_error"]["max"].get<double>(), bound);
  std::printf("sway 20 mm at 0.5 Hz: QP error max %.2f mm rms %.2f mm; PD hold max %.2f mm\n",
              1e3 * qp["com_tracking_error"]["max"].get<double>(), 1e3 * qp["com_tracking_error"]["rms"].get<double>(),
              1e3 * pd["com_tracking_error"]["max"].get<double>());
}

}  // namespace
}  // namespace robodyn::scenarios
