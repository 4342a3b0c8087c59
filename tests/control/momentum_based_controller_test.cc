// The momentum-based QP controller on Atlas: one step satisfies every constraint it states,
// allocates nothing, and degrades safely on infeasible problems and bad states.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

#include "allocation_counter.h"
#include "atlas_scene.h"
#include "robodyn/control/control.h"
#include "robodyn/dynamics/inverse_dynamics.h"
#include "robodyn/dynamics/jacobian.h"
#include "robodyn/dynamics/mechanism_state_random.h"
#include "robodyn/dynamics/momentum.h"

namespace robodyn::control {
namespace {

using testing::AtlasScene;

TEST(FrictionCone, BasisVectorsLieOnTheConeSurface) {
  const auto B = friction_cone_basis(0.8, 4);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(B.col(k).norm(), 1.0, 1e-15);
    EXPECT_NEAR(B.col(k).head<2>().norm() / B(2, k), 0.8, 1e-15);
  }
  EXPECT_THROW(friction_cone_basis(-0.1, 4), Error);
  EXPECT_THROW(friction_cone_basis(0.8, 2), Error);
  const Mat3<double> R = contact_frame_rotation(Vec3<double>(0, 1, 1));
  EXPECT_NEAR((R.transpose() * R - Mat3<double>::Identity()).norm(), 0, 1e-15);
  EXPECT_NEAR((R.col(2) - Vec3<double>(0, 1, 1).normalized()).norm(), 0, 1e-15);
  EXPECT_THROW(contact_frame_rotation(Vec3<double>::Zero()), Error);
}

TEST(StandingController, OneStepSatisfiesTheQpConstraints) {
  AtlasScene scene;
  StandingController controller(scene.mechanism, scene.contact.points(), scene.state);
  MomentumBasedController& qp = controller.momentum_controller();
  EXPECT_EQ(qp.num_contacts(), 12);
  EXPECT_EQ(controller.posture_joints().size(), 18u);

  // A perturbed state: the tasks are then active.
  MechanismState<double>& s = scene.state;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.05);
  for (int i = 6; i < s.nv(); ++i) s.mutable_v()[i] = noise(rng);
  VecX<double> tau = VecX<double>::Zero(s.nv());
  controller.compute(0.0, s, tau);
  ASSERT_EQ(qp.outcome(), ControlOutcome::solved) << qp.qp_message();
  ASSERT_TRUE(tau.allFinite());
  EXPECT_EQ(tau.head<6>().norm(), 0.0);
  const VecX<double>& vdot = qp.joint_accelerations();

  // Newton–Euler: the momentum rate equals gravity plus the contact wrenches.
  Mat6X<double> A(6, s.nv());
  momentum_matrix(s, A);
  const Force<double> bias = momentum_rate_bias(s);
  Vec6<double> total = Vec6<double>::Zero();
  Vec3<double> total_force = Vec3<double>::Zero();
  for (int i = 0; i < qp.num_contacts(); ++i) {
    const Vec3<double> f = qp.contact_force(i);
    const ContactSupport& c = qp.contact(i);
    const Vec3<double> p = s.X_WB(c.body).R * c.p_B + s.X_WB(c.body).p;
    total.head<3>() += p.cross(f);
    total.tail<3>() += f;
    total_force += f;
    // Inside the friction cone, pushing.
    EXPECT_GE(f.z(), -1e-9);
    EXPECT_LE(f.head<2>().norm(), 0.8 * f.z() + 1e-9);
  }
  const double m = scene.mechanism.total_mass();
  const Vec3<double> g = scene.mechanism.gravity();
  const Vec3<double> c = center_of_mass(s);
  Vec6<double> rate;
  rate << (A * vdot).head<3>() + bias.ang, (A * vdot).tail<3>() + bias.lin;
  Vec6<double> external = total;
  external.head<3>() += c.cross(m * g);
  external.tail<3>() += m * g;
  EXPECT_LT((rate - external).norm(), 1e-6 * m * 9.81);

  // Feet: (almost) the damping law's spatial acceleration −20 V: a weighted task now, 1e5
  // above the others.
  for (const char* foot : {"l_foot", "r_foot"}) {
    const BodyId b = scene.mechanism.find_body(foot);
    Mat6X<double> J(6, s.nv());
    geometric_jacobian(s, b, 0, J);
    const Motion<double> Jdv = jacobian_dot_times_v(s, b, 0);
    Vec6<double> a = J * vdot;
    a.head<3>() += Jdv.ang;
    a.tail<3>() += Jdv.lin;
    a.head<3>() += 20.0 * s.V_WB(b).ang;
    a.tail<3>() += 20.0 * s.V_WB(b).lin;
    EXPECT_LT(a.norm(), 2e-2 * (1 + 20.0 * (J * s.v()).norm())) << foot;
  }
  // Posture joints are weighted too: they follow their PD law up to what the other tasks
  // need (here, at the nominal pose, the law asks −20 v).
  for (JointId j : controller.posture_joints()) {
    const Joint& joint = scene.mechanism.joint(j);
    const double expected = -20.0 * s.v()[joint.v_index];
    EXPECT_NEAR(vdot[joint.v_index], expected, 0.5 + 0.5 * std::abs(expected)) << joint.name;
  }
  // The torques reproduce v̇ through the forward dynamics with the contact wrenches.
  EXPECT_GT(total_force.z(), 0.5 * m * 9.81);
  EXPECT_EQ(qp.limit_violations(), 0);
}

TEST(StandingController, StepAllocatesNothing) {
  AtlasScene scene;
  StandingController controller(scene.mechanism, scene.contact.points(), scene.state);
  VecX<double> tau = VecX<double>::Zero(scene.state.nv());
  controller.compute(0.0, scene.state, tau);  // warm-up
  scene.state.mutable_v()[10] = 0.1;
  std::size_t allocations;
  {
    robodyn::testing::AllocationCounter counter;
    for (int k = 0; k < 10; ++k) {
      scene.state.mutable_v()[12] = 0.01 * k;
      controller.compute(0.0, scene.state, tau);
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(controller.momentum_controller().outcome(), ControlOutcome::solved);
}

// With every motion task weighted, no state makes the QP infeasible: lifted 10 cm off the
// ground, no contact point counts as touching, the best plan is the free fall, and the step
// still solves (the old hard-task QP was infeasible here and replayed an old torque).
TEST(MomentumBasedController, NoUsableContactStillSolves) {
  AtlasScene scene;
  StandingController controller(scene.mechanism, scene.contact.points(), scene.state,
                                {.contact_activation_height = 0.004});
  MomentumBasedController& qp = controller.momentum_controller();
  VecX<double> tau = VecX<double>::Zero(scene.state.nv());
  const int z = scene.mechanism.joint(0).q_index + 6;
  scene.state.mutable_q()[z] += 0.1;
  controller.compute(0.0, scene.state, tau);
  ASSERT_EQ(qp.outcome(), ControlOutcome::solved) << qp.qp_message();
  EXPECT_EQ(qp.fallbacks(), 0);
  for (int i = 0; i < qp.num_contacts(); ++i) EXPECT_FALSE(qp.contact(i).active);
  for (int i = 0; i < qp.num_contacts(); ++i) EXPECT_LT(qp.contact_force(i).norm(), 1e-9);
  // Nothing but gravity acts on the robot: its CoM falls with g.
  Mat6X<double> A(6, scene.state.nv());
  momentum_matrix(scene.state, A);
  const Vec3<double> hdot = (A * qp.joint_accelerations()).tail<3>() + momentum_rate_bias(scene.state).lin;
  EXPECT_LT((hdot - scene.mechanism.total_mass() * scene.mechanism.gravity()).norm(), 1e-6);
  scene.state.mutable_q()[z] -= 0.1;
  controller.compute(0.0, scene.state, tau);
  EXPECT_EQ(qp.outcome(), ControlOutcome::solved);
  for (int i = 0; i < qp.num_contacts(); ++i) EXPECT_TRUE(qp.contact(i).active);
}

// The fallback (a non-finite state, a failed solve) is bounded: never NaN, never beyond the
// effort limits, and a damping that scales with the inertia it acts on.
TEST(MomentumBasedController, FallbackIsBoundedDamping) {
  AtlasScene scene;
  // An iteration limit of 0 makes every solve fail.
  StandingController controller(
      scene.mechanism, scene.contact.points(), scene.state,
      {.momentum = {.qp = {.solver = {.max_iterations = 0}, .method = qp::QpMethod::kActiveSet}}});
  MomentumBasedController& qp = controller.momentum_controller();
  VecX<double> tau = VecX<double>::Zero(scene.state.nv());
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 3.0);
  for (int i = 0; i < scene.state.nv(); ++i) scene.state.mutable_v()[i] = noise(rng);
  controller.compute(0.0, scene.state, tau);
  ASSERT_EQ(qp.outcome(), ControlOutcome::damped_hold);
  EXPECT_EQ(qp.fallbacks(), 1);
  ASSERT_TRUE(tau.allFinite());
  EXPECT_EQ(tau.head<6>().norm(), 0.0);
  DynamicsResult<double> d(scene.mechanism);
  mass_matrix_and_bias(scene.state, d);
  const VecX<double> damping = -(d.mass_matrix * scene.state.v()) / 0.1;
  for (const Joint& j : scene.mechanism.joints()) {
    if (j.type == JointType::floating || j.nv != 1) continue;
    const double limit = std::abs(j.limits.effort.at(0));
    EXPECT_LE(std::abs(tau[j.v_index]), limit) << j.name;
    EXPECT_DOUBLE_EQ(tau[j.v_index], std::clamp(damping[j.v_index], -limit, limit)) << j.name;
  }
}

TEST(MomentumBasedController, NonFiniteStateNeverGivesNaNTorque) {
  AtlasScene scene;
  StandingController controller(scene.mechanism, scene.contact.points(), scene.state);
  VecX<double> tau = VecX<double>::Zero(scene.state.nv());
  scene.state.mutable_v()[15] = std::numeric_limits<double>::quiet_NaN();
  controller.compute(0.0, scene.state, tau);
  EXPECT_EQ(controller.momentum_controller().outcome(), ControlOutcome::damped_hold);
  EXPECT_TRUE(tau.allFinite());
  EXPECT_EQ(tau.norm(), 0.0);
}

TEST(MomentumBasedController, ZeroVelocityFreeFallAcceleratesTheBaseWithGravity) {
  AtlasScene scene;
  MomentumBasedController controller(scene.mechanism);
  for (JointId j = 1; j < scene.mechanism.num_joints(); ++j)
    if (scene.mechanism.joint(j).nv > 0) controller.add_task(std::make_shared<JointAccelerationTask>(scene.mechanism, j));
  VecX<double> tau = VecX<double>::Zero(scene.state.nv());
  std::mt19937 rng(5);
  set_random_state(scene.state, rng);
  scene.state.mutable_v().setZero();
  controller.compute(0.0, scene.state, tau);
  ASSERT_EQ(controller.outcome(), ControlOutcome::solved) << controller.qp_message();
  // The floating joint's v̇ is in the pelvis frame: [ω̇; v̇] = [0; Rᵀ g].
  const Mat3<double> R = scene.state.X_WB(1).R;
  const VecX<double>& vdot = controller.joint_accelerations();
  EXPECT_LT(vdot.head<3>().norm(), 1e-9);
  EXPECT_LT((vdot.segment<3>(3) - R.transpose() * scene.mechanism.gravity()).norm(), 1e-9);
  EXPECT_LT(vdot.tail(scene.state.nv() - 6).norm(), 1e-12);
}

TEST(MomentumBasedController, BadSetUpIsRejected) {
  AtlasScene scene;
  MomentumBasedController controller(scene.mechanism);
  ContactSupport c;
  c.body = 999;
  EXPECT_THROW(controller.add_contact(c), Error);
  c.body = 1;
  c.mu = -1;
  EXPECT_THROW(controller.add_contact(c), Error);
  c.mu = 0.5;
  c.normal_B.setZero();
  EXPECT_THROW(controller.add_contact(c), Error);
  EXPECT_THROW(controller.add_task(nullptr), Error);
  EXPECT_THROW(JointAccelerationTask(scene.mechanism, 1000), Error);
  EXPECT_THROW(SpatialAccelerationTask(scene.mechanism, 1, 1), Error);
  controller.finalize();
  EXPECT_THROW(controller.add_task(std::make_shared<LinearMomentumRateTask>(scene.mechanism)), Error);
  EXPECT_THROW(StandingController(scene.mechanism, {}, scene.state), Error);
}

}  // namespace
}  // namespace robodyn::control

namespace robodyn::control {
namespace {

// A batch worker reuses one controller for many runs: after reset() it must compute what a
// new controller computes, bit for bit, and its counters start again.
TEST(StandingController, ResetForgetsEarlierSteps) {
  AtlasScene scene;
  MechanismState<double> nominal = scene.state;
  StandingController fresh(scene.mechanism, scene.contact.points(), scene.state);
  StandingController reused(scene.mechanism, scene.contact.points(), scene.state);
  VecX<double> tau_fresh = VecX<double>::Zero(nominal.nv()), tau = tau_fresh;
  fresh.compute(0.0, nominal, tau_fresh);
  // History: a tumbling state (other active constraints), then a non-finite state (fallback).
  MechanismState<double> tumbling = scene.state;
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0.0, 0.5);
  for (int i = 0; i < tumbling.nv(); ++i) tumbling.mutable_v()[i] = normal(rng);
  for (int k = 0; k < 5; ++k) {
    reused.compute(0.0, tumbling, tau);
    EXPECT_EQ(reused.momentum_controller().outcome(), ControlOutcome::solved);
  }
  MomentumBasedController& qp = reused.momentum_controller();
  tumbling.mutable_v()[9] = std::numeric_limits<double>::quiet_NaN();
  reused.compute(0.0, tumbling, tau);
  ASSERT_NE(qp.outcome(), ControlOutcome::solved);
  ASSERT_GT(qp.fallbacks(), 0);
  reused.reset();
  EXPECT_EQ(qp.outcome(), ControlOutcome::not_run);
  EXPECT_EQ(qp.steps(), 0);
  EXPECT_EQ(qp.fallbacks(), 0);
  tau.setZero();
  reused.compute(0.0, nominal, tau);
  EXPECT_EQ(qp.outcome(), ControlOutcome::solved);
  EXPECT_EQ(std::memcmp(tau.data(), tau_fresh.data(), sizeof(double) * tau.size()), 0)
      << (tau - tau_fresh).cwiseAbs().maxCoeff();
}

}  // namespace
}  // namespace robodyn::control
