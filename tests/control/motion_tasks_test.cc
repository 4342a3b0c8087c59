// Motion tasks inside the QP: a spatial-acceleration task is met hard and (nearly) weighted,
// in world and body coordinates; an achievable centroidal momentum rate is achieved through
// the contact forces; every task's J and b agree with finite differences of the motion.
#include <gtest/gtest.h>

#include <random>

#include "atlas_scene.h"
#include "robodyn/control/control.h"
#include "robodyn/dynamics/jacobian.h"
#include "robodyn/dynamics/mechanism_state_random.h"
#include "robodyn/dynamics/momentum.h"
#include "robodyn/model/joint_kinematics.h"
#include "robodyn/model/urdf_mechanism.h"
#include "models_dir.h"

namespace robodyn::control {
namespace {

Motion<double> random_motion(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Motion<double>(Vec3<double>(n(rng), n(rng), n(rng)), Vec3<double>(n(rng), n(rng), n(rng)));
}

TEST(MotionTasks, SpatialAccelerationTaskIsMetHardAndWeighted) {
  const Mechanism atlas = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf");
  MechanismState<double> state(atlas);
  std::mt19937 rng(11);
  const BodyId hand = atlas.find_body("l_hand");
  for (TaskFrame frame : {TaskFrame::world, TaskFrame::body}) {
    for (double weight : {-1.0, 1e4}) {
      set_random_state(state, rng);
      MomentumBasedController qp(atlas, {.torque_limits = false});
      auto task = std::make_shared<SpatialAccelerationTask>(atlas, hand, 0, frame);
      const Motion<double> a = random_motion(rng);
      task->set_desired(a);
      qp.add_task(task, weight);
      VecX<double> tau = VecX<double>::Zero(atlas.nv());
      qp.compute(0.0, state, tau);
      ASSERT_EQ(qp.outcome(), ControlOutcome::solved) << qp.qp_message();
      const VecX<double> error = task->error(qp.joint_accelerations());
      EXPECT_LT(error.norm(), weight < 0 ? 1e-8 : 1e-3 * (a.ang.norm() + a.lin.norm()))
          << "frame " << static_cast<int>(frame) << " weight " << weight;
      // The torques realize v̇: forward dynamics of τ gives v̇ back (fixed base, no contact).
    }
  }
}

TEST(MotionTasks, AchievableCentroidalMomentumRateIsAchieved) {
  testing::AtlasScene scene;
  std::mt19937 rng(12);
  MechanismState<double>& s = scene.state;
  std::normal_distribution<double> n(0.0, 0.2);
  for (int i = 0; i < s.nv(); ++i) s.mutable_v()[i] = n(rng);
  MomentumBasedController qp(scene.mechanism);
  for (const ContactPoint& p : scene.contact.points()) qp.add_contact({.name = p.name, .body = p.body, .p_B = p.p_B});
  auto momentum = std::make_shared<MomentumRateTask>(scene.mechanism);
  qp.add_task(momentum, 10.0);
  // A rate the contacts can produce: random pyramid multipliers on every point, plus gravity.
  const auto B = friction_cone_basis(0.8, 4);
  const Vec3<double> c = center_of_mass(s);
  Force<double> rate;  // about the CoM
  std::uniform_real_distribution<double> u(0.0, 40.0);
  for (const ContactPoint& p : scene.contact.points()) {
    const Vec3<double> f = s.X_WB(p.body).R * (B * Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)));
    const Vec3<double> r = s.X_WB(p.body).R * p.p_B + s.X_WB(p.body).p - c;
    rate.ang += r.cross(f);
    rate.lin += f;
  }
  rate.lin += scene.mechanism.total_mass() * scene.mechanism.gravity();
  momentum->set_desired(rate);
  VecX<double> tau = VecX<double>::Zero(s.nv());
  qp.compute(0.0, s, tau);
  ASSERT_EQ(qp.outcome(), ControlOutcome::solved) << qp.qp_message();
  const VecX<double> error = momentum->error(qp.joint_accelerations());
  EXPECT_LT(error.norm(), 1e-3 * (rate.ang.norm() + rate.lin.norm()));
}

// Finite differences along a trajectory with constant v̇: the task's J v̇ + b (desired 0) is
// the derivative of the velocity quantity it constrains.
TEST(MotionTasks, JacobiansAndBiasesMatchFiniteDifferences) {
  const Mechanism atlas = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf", {.floating = true});
  MechanismState<double> state(atlas), moved(atlas);
  std::mt19937 rng(13);
  set_random_state(state, rng);
  VecX<double> vdot = VecX<double>::Random(atlas.nv());
  ControlContext context(atlas);
  context.update(state);
  const BodyId hand = atlas.find_body("r_hand"), foot = atlas.find_body("l_foot");
  const Vec3<double> p_B(0.05, -0.02, 0.1);
  PointAccelerationTask point(atlas, hand, p_B);
  LinearMomentumRateTask linear(atlas);
  MomentumRateTask centroidal(atlas);
  AngularMomentumRateTask angular(atlas);
  SpatialAccelerationTask relative(atlas, hand, foot);
  for (MotionTask* t : std::initializer_list<MotionTask*>{&point, &linear, &centroidal, &angular, &relative})
    t->update(state, context);

  // Velocity-level quantities at time h along q(h) = q ⊕ (v h + ½ v̇ h²), v(h) = v + v̇ h.
  auto quantities = [&](MechanismState<double>& s) {
    VecX<double> out(3 + 3 + 6 + 6);
    const Transform<double>& X = s.X_WB(hand);
    const Vec3<double> p = X.R * p_B + X.p;
    out.head<3>() = s.V_WB(hand).lin + s.V_WB(hand).ang.cross(p);
    const Momentum<double> h = momentum(s);
    const Vec3<double> c = center_of_mass(s);
    out.segment<3>(3) = h.lin;
    out.segment<3>(6) = h.ang - c.cross(h.lin);
    out.segment<3>(9) = h.lin;
    Mat6X<double> J(6, atlas.nv());
    geometric_jacobian(s, hand, foot, J);
    out.tail<6>() = J * s.v();
    return out;
  };
  const double h = 1e-6;
  auto advance = [&](double dt) {
    moved.set_q(state.q());
    moved.set_v(state.v());
    VecX<double> qdot(atlas.nq());
    // Integrate with many small steps of the exact joint kinematics.
    const int steps = 20;
    for (int k = 0; k < steps; ++k) {
      const double tk = dt * k / steps, step = dt / steps;
      VecX<double> v = state.v() + vdot * (tk + 0.5 * step);
      moved.set_v(v);
      for (const Joint& j : atlas.joints())
        velocity_to_configuration_derivative(j, moved.q().data() + j.q_index, v.data() + j.v_index,
                                             qdot.data() + j.q_index);
      VecX<double> q = moved.q() + step * qdot;
      moved.set_q(q);
      moved.normalize_q();
    }
    moved.set_v(state.v() + vdot * dt);
    return quantities(moved);
  };
  const VecX<double> rate = (advance(h) - advance(-h)) / (2 * h);
  EXPECT_LT((point.error(vdot) - rate.head<3>()).norm(), 1e-5 * (1 + rate.head<3>().norm()));
  EXPECT_LT((linear.error(vdot) - rate.segment<3>(3)).norm(), 1e-5 * (1 + rate.segment<3>(3).norm()));
  EXPECT_LT((centroidal.error(vdot) - rate.segment<6>(6)).norm(), 1e-5 * (1 + rate.segment<6>(6).norm()));
  EXPECT_LT((angular.error(vdot) - rate.segment<3>(6)).norm(), 1e-5 * (1 + rate.segment<3>(6).norm()));
  EXPECT_LT((relative.error(vdot) - rate.tail<6>()).norm(), 1e-5 * (1 + rate.tail<6>().norm()));
}

}  // namespace
}  // namespace robodyn::control
