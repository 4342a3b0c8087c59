// PushDisturbance: Jᵀ F matches the point Jacobian, the push changes a free-floating robot's
// linear momentum by exactly F·Δt (and nothing outside the window), and the wrapper keeps a
// digital inner controller's period and ticks.
#include <gtest/gtest.h>

#include <random>

#include "allocation_counter.h"
#include "robodyn/dynamics/jacobian.h"
#include "robodyn/dynamics/mechanism_state_random.h"
#include "robodyn/dynamics/momentum.h"
#include "robodyn/model/random_mechanism.h"
#include "robodyn/sim/disturbance.h"
#include "robodyn/sim/simulate.h"

namespace robodyn {
namespace {

Mechanism free_robot() {
  std::vector<JointType> types(5, JointType::revolute);
  return random_tree_mechanism(types, 21, /*floating=*/true);
}

TEST(PushDisturbance, GeneralizedForceIsPointJacobianTransposeTimesForce) {
  const Mechanism m = free_robot();
  MechanismState<double> state(m);
  std::mt19937 rng(3);
  set_random_state(state, rng);
  const BodyId body = m.num_bodies() - 1;
  const Vec3<double> p_B(0.1, -0.2, 0.3), F(20, -5, 7);
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jp;
  point_jacobian(state, body, p_B, Jp);
  VecX<double> tau = VecX<double>::Constant(m.nv(), 1.0);
  testing::AllocationCounter counter;
  add_point_force(state, body, p_B, F, tau);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_LT((tau - VecX<double>::Constant(m.nv(), 1.0) - Jp.transpose() * F).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(PushDisturbance, LinearMomentumOfAFreeRobotChangesByForceTimesDuration) {
  const Mechanism m = free_robot();
  MechanismState<double> state(m);
  std::mt19937 rng(4);
  set_random_state(state, rng);
  const Vec6<double> h0 = momentum(state).vector();
  PushOptions push;
  push.body = 2;
  push.point = Vec3<double>(0.05, 0.1, -0.1);
  push.force = Vec3<double>(50, 0, 0);
  push.start = 0.1;
  push.duration = 0.1;
  PushDisturbance disturbance(nullptr, push);
  SimulationOptions<double> options;
  options.integrator = IntegratorKind::rk4;
  options.integrator_options.dt = 1e-3;
  options.record = false;
  ASSERT_TRUE(simulate<double>(state, 0.3, &disturbance, options).ok());
  const Vec6<double> h1 = momentum(state).vector();
  const Vec3<double> expected = m.total_mass() * m.gravity() * 0.3 + push.force * push.duration;
  // RK4 integrates a force that is constant over each step exactly; the window's ends fall on
  // step boundaries, where the end stages of the two boundary steps cancel.
  EXPECT_LT((h1.tail<3>() - h0.tail<3>() - expected).norm(), 1e-6 * push.force.norm() * push.duration)
      << (h1.tail<3>() - h0.tail<3>()).transpose();
  EXPECT_FALSE(disturbance.active(0.0999));
  EXPECT_TRUE(disturbance.active(0.1));
  EXPECT_FALSE(disturbance.active(0.2));
}

TEST(PushDisturbance, ForwardsADigitalControllersPeriodAndTicks) {
  const Mechanism m = free_robot();
  MechanismState<double> state(m);
  state.set_zero();
  FunctionController<double> inner([](double, MechanismState<double>&, VecX<double>& tau) { tau.setConstant(1.0); });
  PeriodicController<double> periodic(0.01, inner, m.nv());
  PushOptions push;
  push.force = Vec3<double>(0, 10, 0);
  push.start = 0.05;
  PushDisturbance disturbance(&periodic, push);
  EXPECT_DOUBLE_EQ(disturbance.period(), 0.01);
  SimulationOptions<double> options;
  options.integrator = IntegratorKind::rk4;
  options.integrator_options.dt = 2.5e-3;
  options.record = false;
  const auto result = simulate<double>(state, 0.1, &disturbance, options);
  ASSERT_TRUE(result.ok()) << result.message;
  EXPECT_EQ(periodic.num_ticks(), 10);
  EXPECT_FALSE(disturbance.failed());
}

}  // namespace
}  // namespace robodyn
