// Per-joint-type coordinate maps: q̇ ↔ v round trips, and the motion subspace agrees with
// the derivative of the joint transform (d/dt X_J(q(t)) along q̇ = map(v) is the child
// twist S v, checked with the Dual scalar). Tolerance 1e-12: O(1) quantities, a few flops.
#include <gtest/gtest.h>

#include <random>

#include "robodyn/model/joint_kinematics.h"
#include "robodyn/model/random_mechanism.h"

namespace robodyn {
namespace {

class JointTypes : public ::testing::TestWithParam<JointType> {};

TEST_P(JointTypes, VelocityMapsRoundTripAndMatchMotionSubspace) {
  const Mechanism m = random_tree_mechanism({GetParam()}, 17);
  const Joint& j = m.joint(0);
  ASSERT_EQ(j.type, GetParam());
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<double> q(j.nq), v(j.nv), qdot(j.nq), v_back(j.nv);
    random_configuration(j, rng, q.data());
    for (double& x : v) x = n(rng);
    velocity_to_configuration_derivative(j, q.data(), v.data(), qdot.data());
    configuration_derivative_to_velocity(j, q.data(), qdot.data(), v_back.data());
    for (int i = 0; i < j.nv; ++i) EXPECT_NEAR(v_back[i], v[i], 1e-12);
    // Twist of the child w.r.t. the joint frame, in the child frame, from X_J(q + ε q̇).
    std::vector<Dual> qd(j.nq);
    for (int i = 0; i < j.nq; ++i) qd[i] = Dual(q[i], qdot[i]);
    const Transform<Dual> X = joint_transform<Dual>(j, qd.data());
    Mat3<double> R, Rdot;
    Vec3<double> pdot;
    for (int r = 0; r < 3; ++r) {
      pdot[r] = X.p[r].d;
      for (int c = 0; c < 3; ++c) {
        R(r, c) = X.R(r, c).v;
        Rdot(r, c) = X.R(r, c).d;
      }
    }
    const Vec3<double> omega = vee(Mat3<double>(R.transpose() * Rdot));  // body angular velocity
    const Vec3<double> lin = R.transpose() * pdot;                       // body linear velocity
    Vec6<double> expected = Vec6<double>::Zero();
    for (int i = 0; i < j.nv; ++i) expected += j.S.col(i) * v[i];
    EXPECT_LT((omega - expected.head<3>()).norm(), 1e-12);
    EXPECT_LT((lin - expected.tail<3>()).norm(), 1e-12);
  }
}

TEST_P(JointTypes, ZeroAndRandomConfigurationsAreNormalized) {
  const Mechanism m = random_tree_mechanism({GetParam()}, 5);
  const Joint& j = m.joint(0);
  std::vector<double> q(j.nq);
  zero_configuration(j, q.data());
  EXPECT_TRUE(is_configuration_normalized(j, q.data()));
  std::mt19937 rng(1);
  random_configuration(j, rng, q.data());
  EXPECT_TRUE(is_configuration_normalized(j, q.data()));
  if (j.type == JointType::floating || j.type == JointType::spherical) {
    for (double& x : q) x *= 2.0;
    EXPECT_FALSE(is_configuration_normalized(j, q.data()));
    normalize_configuration(j, q.data());
    EXPECT_TRUE(is_configuration_normalized(j, q.data()));
  }
}

INSTANTIATE_TEST_SUITE_P(All, JointTypes,
                         ::testing::Values(JointType::revolute, JointType::prismatic, JointType::floating,
                                           JointType::planar, JointType::spherical),
                         [](const auto& info) { return std::string(joint_type_name(info.param)); });

}  // namespace
}  // namespace robodyn
