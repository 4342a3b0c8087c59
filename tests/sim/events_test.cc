// Stop conditions in simulate(): the crossing time is located, the run ends there with the
// event state kept; and a NaN divergence keeps the trajectory so far.
#include <gtest/gtest.h>

#include <cmath>

#include "robodyn/dynamics/momentum.h"
#include "robodyn/model/mechanism_builder.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/sim.h"
#include "models_dir.h"

namespace robodyn {
namespace {

Mechanism free_ball() {
  MechanismBuilder b("ball");
  const BodyId body =
      b.add_body("ball", SpatialInertia<double>::from_com(1.0, Vec3<double>::Zero(), Mat3<double>::Identity() * 4e-3));
  JointSpec j;
  j.name = "ball_to_world";
  j.type = JointType::floating;
  j.child = body;
  b.add_joint(j);
  return b.build();
}

// z of the floating base (q = [qw qx qy qz px py pz]).
double height(const MechanismState<double>& s) { return s.q()[6]; }

SimulationResult<double> drop(const Mechanism& ball, IntegratorKind kind, double dt,
                              std::vector<StopCondition<double>> conditions, MechanismState<double>& s) {
  s.mutable_q() << 1, 0, 0, 0, 0, 0, 1.0;  // at rest 1 m up
  SimulationOptions<double> o;
  o.integrator = kind;
  o.integrator_options.dt = dt;
  o.stop_conditions = std::move(conditions);
  return simulate<double>(s, 2.0, nullptr, o);
}

StopCondition<double> below(double h) {
  return {"height below " + std::to_string(h) + " m", [h](double, MechanismState<double>& s) { return height(s) - h; },
          StopCondition<double>::Direction::falling};
}

class BallDropEvent : public testing::TestWithParam<std::pair<IntegratorKind, double>> {};

TEST_P(BallDropEvent, StopsWhereTheHeightCrossesHalfAMetre) {
  const Mechanism ball = free_ball();
  const auto [kind, dt] = GetParam();
  MechanismState<double> s(ball);
  const auto r = drop(ball, kind, dt, {below(0.5)}, s);
  // Free fall is a quadratic in t: RK4, MK4 and DP5 (and DP5's cubic Hermite dense output)
  // reproduce it to rounding, ROS2 (second order, exact Jacobian) too, so the located time is
  // off only by the bracket width (1e-9 s) plus rounding.
  const double t_expected = std::sqrt(2 * 0.5 / 9.81);
  ASSERT_EQ(r.status, SimulationStatus::stopped_by_event) << r.message;
  EXPECT_EQ(r.event, 0);
  EXPECT_NEAR(r.final_time, t_expected, 2e-9);
  EXPECT_NE(r.message.find("'height below 0.500000 m' at t = 0.319275"), std::string::npos) << r.message;
  // The event side of the bracket: at or just below 0.5 m (speed 3.1 m/s × 1e-9 s).
  EXPECT_LE(height(s), 0.5);
  EXPECT_GT(height(s), 0.5 - 1e-8);
  EXPECT_NEAR(s.v()[5], -9.81 * t_expected, 1e-7);  // v = [ω; R^T ṗ], R = I
  ASSERT_GT(r.trajectory.size(), 1);
  EXPECT_EQ(r.trajectory.t.back(), r.final_time);
  EXPECT_EQ(r.trajectory.q.back(), s.q());
  // Earlier samples are before the event and above 0.5 m.
  for (int i = 0; i + 1 < r.trajectory.size(); ++i) {
    EXPECT_LT(r.trajectory.t[i], r.final_time);
    EXPECT_GT(r.trajectory.q[i][6], 0.5);
  }
}

// Steps much longer than the bracket (10 ms, 25 ms) so the crossing is inside a step.
INSTANTIATE_TEST_SUITE_P(Integrators, BallDropEvent,
                         testing::Values(std::make_pair(IntegratorKind::rk4, 1e-2),
                                         std::make_pair(IntegratorKind::munthe_kaas4, 2.5e-2),
                                         std::make_pair(IntegratorKind::dormand_prince, 1e-2),
                                         std::make_pair(IntegratorKind::rosenbrock2, 1e-2)));

TEST(Events, EarliestOfSeveralWinsAndDirectionFilters) {
  const Mechanism ball = free_ball();
  MechanismState<double> s(ball);
  // A rising condition on a falling ball never fires; of two falling ones the higher fires first.
  StopCondition<double> rising{"height above 0.9 m", [](double, MechanismState<double>& st) { return height(st) - 0.9; },
                               StopCondition<double>::Direction::rising};
  const auto r = drop(ball, IntegratorKind::rk4, 5e-2, {below(0.2), rising, below(0.7)}, s);
  ASSERT_EQ(r.status, SimulationStatus::stopped_by_event) << r.message;
  EXPECT_EQ(r.event, 2);
  EXPECT_NEAR(r.final_time, std::sqrt(2 * 0.3 / 9.81), 2e-9);

  MechanismState<double> s2(ball);
  const auto r2 = drop(ball, IntegratorKind::rk4, 1e-2, {rising}, s2);
  EXPECT_EQ(r2.status, SimulationStatus::completed) << r2.message;
  EXPECT_EQ(r2.event, -1);
}

TEST(Events, TimeConditionLandsOnItsTimeAndSamplesStopBeforeIt) {
  // g = t − 0.123 with dense sampling every 10 ms: the samples up to 0.12 are kept, then the event.
  const Mechanism ball = free_ball();
  MechanismState<double> s(ball);
  s.mutable_q() << 1, 0, 0, 0, 0, 0, 1.0;
  SimulationOptions<double> o;
  o.integrator = IntegratorKind::dormand_prince;
  o.sample_interval = 0.01;
  o.stop_conditions = {{"timer", [](double t, MechanismState<double>&) { return t - 0.123; }}};
  const auto r = simulate<double>(s, 1.0, nullptr, o);
  ASSERT_EQ(r.status, SimulationStatus::stopped_by_event) << r.message;
  EXPECT_NEAR(r.final_time, 0.123, 2e-9);
  ASSERT_EQ(r.trajectory.size(), 14);  // t = 0, 0.01 … 0.12, 0.123
  EXPECT_NEAR(r.trajectory.t[12], 0.12, 1e-12);
  EXPECT_NEAR(height(s), 1.0 - 0.5 * 9.81 * 0.123 * 0.123, 1e-9);
}

TEST(Events, LimpAtlasStopsWhenItsCentreOfMassFallsBelowHalfAMetre) {
  // Atlas on its 12 foot points with zero torque folds at the knees; only the feet touch the
  // ground, so its CoM drops through 0.5 m. The condition reads the CoM from the state.
  const Mechanism atlas = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf", {.floating = true});
  const SoftContact ground(atlas, contact_points_from_collisions(atlas), {HalfSpace::ground()}, atlas_contact_model());
  for (IntegratorKind kind : {IntegratorKind::rk4, IntegratorKind::dormand_prince}) {
    MechanismState<double> state(atlas);
    set_atlas_nominal_configuration(state);
    place_on_ground(state, ground);
    SimulationOptions<double> o;
    o.integrator = kind;
    o.integrator_options.dt = 1e-3;
    o.integrator_options.abs_tol = o.integrator_options.rel_tol = 1e-6;
    o.contact = &ground;
    o.stop_conditions = {{"CoM below 0.5 m", [](double, MechanismState<double>& s) { return center_of_mass(s).z() - 0.5; },
                          StopCondition<double>::Direction::falling}};
    const auto r = simulate<double>(state, 3.0, nullptr, o);
    ASSERT_EQ(r.status, SimulationStatus::stopped_by_event) << integrator_name(kind) << ": " << r.message;
    EXPECT_NE(r.message.find("'CoM below 0.5 m'"), std::string::npos);
    EXPECT_GT(r.final_time, 0.2);  // a fall from 1.1 m takes at least √(2·0.6/g) = 0.35 s
    // The kept state is on the crossed side, within |ż|·1e-9 s (|ż| < 10 m/s) of 0.5 m.
    const double z = center_of_mass(state).z();
    EXPECT_LE(z, 0.5) << integrator_name(kind);
    EXPECT_GT(z, 0.5 - 1e-8) << integrator_name(kind);
    EXPECT_EQ(r.trajectory.q.back(), state.q());
  }
}

TEST(Events, MissingFunctionIsAnError) {
  const Mechanism ball = free_ball();
  MechanismState<double> s(ball);
  SimulationOptions<double> o;
  o.stop_conditions = {{"empty", {}}};
  EXPECT_THROW(simulate<double>(s, 0.1, nullptr, o), Error);
}

TEST(Simulate, NotANumberStopsTheRunAndKeepsTheTrajectorySoFar) {
  const Mechanism m = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/rbd_test_urdf/Acrobot.urdf");
  // A controller that breaks at t = 0.0503 s (as a bad division would): τ becomes NaN, which
  // the plant's actuators reject (issue 22: it used to pass and come back as a diverged state).
  FunctionController<double> breaks([](double t, MechanismState<double>&, VecX<double>& tau) {
    if (t >= 0.0503) tau.setConstant(std::nan(""));
  });
  MechanismState<double> state(m);
  state.mutable_q() << 0.3, -0.2;
  SimulationOptions<double> options;
  options.integrator = IntegratorKind::rk4;
  options.integrator_options.dt = 1e-3;
  const auto r = simulate<double>(state, 1.0, &breaks, options);
  ASSERT_EQ(r.status, SimulationStatus::controller_failure) << r.message;
  EXPECT_NE(r.message.find("non-finite torque on shoulder (NaN)"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("last good state kept at t = 0.05"), std::string::npos) << r.message;
  EXPECT_NEAR(r.final_time, 0.05, 1e-12);
  // Samples every 10 ms up to the last good state, all finite.
  ASSERT_EQ(r.trajectory.size(), 6);
  EXPECT_NEAR(r.trajectory.t.back(), 0.05, 1e-12);
  for (int i = 0; i < r.trajectory.size(); ++i) {
    EXPECT_TRUE(r.trajectory.q[i].allFinite());
    EXPECT_TRUE(r.trajectory.v[i].allFinite());
  }
  EXPECT_TRUE(state.q().allFinite());
  EXPECT_EQ(state.q(), r.trajectory.q.back());
}

}  // namespace
}  // namespace robodyn
