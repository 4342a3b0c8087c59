// The MuJoCo peer on the Acrobot (a double pendulum about y) against the textbook closed
// form (Underactuated Robotics ch. 3; the same formulas RigidBodyDynamics.jl tests with):
//   M = [I1 + I2 + m2 l1^2 + 2 m2 l1 lc2 c2,  I2 + m2 l1 lc2 c2;  sym,  I2]
//   C = [-2 m2 l1 lc2 s2 v2,  -m2 l1 lc2 s2 v2;  m2 l1 lc2 s2 v1,  0]
//   G = [m1 g lc1 s1 + m2 g (l1 s1 + lc2 s12);  m2 g lc2 s12]
// with signed offsets along the link z axis (negative: hanging down), I1, I2 about the
// joints, g = -9.81. The parameters are read from the URDF itself.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "peers/mujoco_peer.h"
#include "urdf_facts.h"
#include "models_dir.h"

namespace robodyn::peers {
namespace {

const std::string kAcrobot = std::string(ROBODYN_MODELS_DIR) + "/rbd_test_urdf/Acrobot.urdf";

struct DoublePendulum {
  double m1, m2, lc1, lc2, l1, I1, I2;
  static constexpr double g = -9.81;

  Eigen::Matrix2d M(const Eigen::Vector2d& q) const {
    const double c2 = std::cos(q[1]);
    Eigen::Matrix2d out;
    out << I1 + I2 + m2 * l1 * l1 + 2 * m2 * l1 * lc2 * c2, I2 + m2 * l1 * lc2 * c2,
        I2 + m2 * l1 * lc2 * c2, I2;
    return out;
  }
  Eigen::Matrix2d C(const Eigen::Vector2d& q, const Eigen::Vector2d& v) const {
    const double s2 = std::sin(q[1]);
    Eigen::Matrix2d out;
    out << -2 * m2 * l1 * lc2 * s2 * v[1], -m2 * l1 * lc2 * s2 * v[1], m2 * l1 * lc2 * s2 * v[0], 0;
    return out;
  }
  Eigen::Vector2d G(const Eigen::Vector2d& q) const {
    const double s1 = std::sin(q[0]), s12 = std::sin(q[0] + q[1]);
    return {m1 * g * lc1 * s1 + m2 * g * (l1 * s1 + lc2 * s12), m2 * g * lc2 * s12};
  }
};

class AcrobotPeer : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto facts = testing::read_urdf_facts(kAcrobot);
    const auto& upper = facts.inertials.at("upper_link");
    const auto& lower = facts.inertials.at("lower_link");
    const auto& shoulder = facts.joint("shoulder");
    const auto& elbow = facts.joint("elbow");
    // The closed form holds for axes along y with every offset in the x-z plane along z
    // (offsets along y, the axis, do not matter).
    ASSERT_EQ(shoulder.axis, Eigen::Vector3d::UnitY());
    ASSERT_EQ(elbow.axis, Eigen::Vector3d::UnitY());
    ASSERT_EQ(upper.com.x(), 0.0);
    ASSERT_EQ(lower.com.x(), 0.0);
    ASSERT_EQ(elbow.xyz.x(), 0.0);
    p_.m1 = upper.mass;
    p_.m2 = lower.mass;
    p_.lc1 = upper.com.z();
    p_.lc2 = lower.com.z();
    p_.l1 = elbow.xyz.z();
    p_.I1 = upper.inertia(1, 1) + p_.m1 * p_.lc1 * p_.lc1;  // parallel axis: about the joint
    p_.I2 = lower.inertia(1, 1) + p_.m2 * p_.lc2 * p_.lc2;
  }

  DoublePendulum p_{};
  std::mt19937 rng_{20261213};
  std::normal_distribution<double> normal_{0.0, 1.0};
  Eigen::Vector2d random2() { return {normal_(rng_), normal_(rng_)}; }
};

// Entries are O(1..10); the closed form and MuJoCo's recursions each round at ~1e-16 per
// operation over a few dozen operations, so 1e-12 is loose by 100x and still catches any
// parameter or sign error (those are >= 1e-3 here).
constexpr double kTol = 1e-12;

TEST_F(AcrobotPeer, SizesAndNames) {
  MujocoPeer peer(kAcrobot, false,
                  {{"shoulder", PeerJoint::Kind::revolute}, {"elbow", PeerJoint::Kind::revolute}});
  EXPECT_EQ(peer.nq(), 2);
  EXPECT_EQ(peer.nv(), 2);
  EXPECT_EQ(peer.mujoco_joint_names(), (std::vector<std::string>{"shoulder", "elbow"}));
  EXPECT_DOUBLE_EQ(peer.total_mass(), p_.m1 + p_.m2);
}

TEST_F(AcrobotPeer, MassMatrixBiasAndInverseDynamicsMatchClosedForm) {
  MujocoPeer peer(kAcrobot, false,
                  {{"shoulder", PeerJoint::Kind::revolute}, {"elbow", PeerJoint::Kind::revolute}});
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector2d q = random2(), v = random2(), vdot = random2();
    peer.set_state(q, v);
    const Eigen::Matrix2d M = p_.M(q);
    // v != 0: had the URDF damping (0.1 N m s) been kept, the bias would be off by 0.1 v.
    const Eigen::Vector2d bias = p_.C(q, v) * v + p_.G(q);
    EXPECT_TRUE(peer.mass_matrix().isApprox(M, kTol)) << peer.mass_matrix() << "\nvs\n" << M;
    EXPECT_LT((peer.dynamics_bias() - bias).norm(), kTol) << peer.dynamics_bias().transpose();
    EXPECT_LT((peer.inverse_dynamics(vdot) - (M * vdot + bias)).norm(), kTol);
    const Eigen::Vector2d tau = random2();
    // M is well conditioned (cond < 50 here), so the solve adds at most ~1e-14.
    EXPECT_LT((peer.forward_dynamics(tau) - M.ldlt().solve(tau - bias)).norm(), kTol);
  }
}

TEST_F(AcrobotPeer, JointOrderFollowsTheGivenNames) {
  MujocoPeer peer(kAcrobot, false,
                  {{"elbow", PeerJoint::Kind::revolute}, {"shoulder", PeerJoint::Kind::revolute}});
  const Eigen::Vector2d q = random2(), v = random2();
  peer.set_state(q.reverse(), v.reverse());  // robodyn order: elbow, shoulder
  const Eigen::Matrix2d M = p_.M(q);
  Eigen::Matrix2d swapped;
  swapped << M(1, 1), M(1, 0), M(0, 1), M(0, 0);
  EXPECT_TRUE(peer.mass_matrix().isApprox(swapped, kTol));
  EXPECT_LT((peer.dynamics_bias() - (p_.C(q, v) * v + p_.G(q)).reverse()).norm(), kTol);
}

TEST_F(AcrobotPeer, KineticAndPotentialEnergy) {
  MujocoPeer peer(kAcrobot, false);
  const Eigen::Vector2d q = random2(), v = random2();
  peer.set_state(q, v);
  EXPECT_NEAR(peer.kinetic_energy(), 0.5 * v.dot(p_.M(q) * v), kTol);
  // Potential energy -m g z of both CoMs (MuJoCo's zero is z = 0, the shoulder height).
  const double z1 = p_.lc1 * std::cos(q[0]);
  const double z2 = p_.l1 * std::cos(q[0]) + p_.lc2 * std::cos(q[0] + q[1]);
  EXPECT_NEAR(peer.potential_energy(), -(p_.m1 * z1 + p_.m2 * z2) * DoublePendulum::g, kTol);
}

}  // namespace
}  // namespace robodyn::peers
