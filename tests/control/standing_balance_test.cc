// Atlas balancing in simulation under the QP standing controller at 300 Hz (zero-order hold),
// from AtlasRobot.jl's nominal pose on soft ground: the acceptance figures.
#include <gtest/gtest.h>

#include "atlas_scene.h"
#include "robodyn/control/standing_controller.h"
#include "robodyn/dynamics/momentum.h"
#include "robodyn/sim/disturbance.h"
#include "robodyn/sim/sim.h"

namespace robodyn::control {
namespace {

using testing::AtlasScene;

struct BalanceRun {
  SimulationResult<double> result;
  double com_min = 0, com_max = 0, com_final = 0, com_target = 0, slip = 0, final_speed = 0;
  long fallbacks = 0;
};

/// Balances for `duration` s; with push_newtons ≠ 0, the pelvis is pushed forward that hard
/// for 0.1 s from t = 1 s.
BalanceRun run_balance(double duration, double push_newtons = 0.0) {
  AtlasScene scene;
  StandingController standing(scene.mechanism, scene.contact.points(), scene.state);
  PeriodicController<double> periodic(1.0 / 300.0, standing, scene.state.nv());
  PushDisturbance push(&periodic, {.body = scene.mechanism.find_body("pelvis"),
                                   .force = Vec3<double>(push_newtons, 0, 0),
                                   .start = 1.0,
                                   .duration = 0.1});
  StandingMonitor monitor(scene.state, &scene.contact);
  SimulationOptions<double> options;
  options.integrator = IntegratorKind::rk4;
  options.integrator_options.dt = 1.0 / 600.0;
  options.contact = &scene.contact;
  options.record = false;
  options.on_sample = [&](double, MechanismState<double>& s) {
    monitor.update(s);
    return true;
  };
  BalanceRun run;
  run.result = simulate(scene.state, duration, &push, options);
  run.com_min = monitor.com_height_min();
  run.com_max = monitor.com_height_max();
  run.com_final = center_of_mass(scene.state).z();
  run.com_target = standing.com_target().z();
  run.slip = monitor.max_foot_slip();
  run.final_speed = scene.state.v().norm();
  run.fallbacks = standing.momentum_controller().fallbacks();
  return run;
}

TEST(StandingBalance, AtlasStandsTenSecondsAt300Hz) {
  const BalanceRun run = run_balance(10.0);
  ASSERT_TRUE(run.result.ok()) << run.result.message;
  EXPECT_EQ(run.result.controller_ticks, 3000);
  EXPECT_EQ(run.fallbacks, 0);
  EXPECT_LT(std::abs(run.com_min - run.com_target), 0.02);
  EXPECT_LT(std::abs(run.com_max - run.com_target), 0.02);
  EXPECT_LT(run.final_speed, 1e-3);
  EXPECT_LT(run.slip, 1e-3);
  std::printf("CoM z target %.4f min %.4f max %.4f final %.4f; |v| %.2e; slip %.2e m; wall %.2f s\n",
              run.com_target, run.com_min, run.com_max, run.com_final, run.final_speed, run.slip,
              run.result.wall_time);
}

TEST(StandingBalance, AtlasRecoversFromA50NewtonPushOnThePelvis) {
  const BalanceRun run = run_balance(6.0, 50.0);
  ASSERT_TRUE(run.result.ok()) << run.result.message;
  EXPECT_EQ(run.fallbacks, 0);
  EXPECT_LT(std::abs(run.com_min - run.com_target), 0.02);
  EXPECT_LT(std::abs(run.com_max - run.com_target), 0.02);
  EXPECT_LT(std::abs(run.com_final - run.com_target), 1e-3);
  EXPECT_LT(run.final_speed, 1e-3);
  EXPECT_LT(run.slip, 1e-3);
  std::printf("after the push: CoM z %.4f..%.4f (target %.4f); |v| %.2e; slip %.2e m\n", run.com_min, run.com_max,
              run.com_target, run.final_speed, run.slip);
}

}  // namespace
}  // namespace robodyn::control
