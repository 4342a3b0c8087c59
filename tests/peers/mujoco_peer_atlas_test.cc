// The MuJoCo peer on Atlas, fixed and floating base: model facts against the URDF read
// independently, structural identities, and the floating-base convention map checked
// against quantities MuJoCo computes by other routes (body velocities, energy, free fall).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "peers/mujoco_peer.h"
#include "robodyn/common/error.h"
#include "urdf_facts.h"
#include "models_dir.h"

namespace robodyn::peers {
namespace {

const std::string kAtlas = std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf";
constexpr double kG = 9.81;

// A state in robodyn's conventions as the benchmarks draw it: random unit quaternion,
// position in [-0.5, 0.5]^3, joint angles N(0, 1), velocities U[0, 1).
struct Sampler {
  std::mt19937 rng{42};
  std::normal_distribution<double> normal{0.0, 1.0};
  std::uniform_real_distribution<double> unit{0.0, 1.0};

  Eigen::VectorXd q(const MujocoPeer& peer) {
    Eigen::VectorXd q(peer.nq());
    for (int i = 0; i < q.size(); ++i) q[i] = normal(rng);
    if (peer.floating()) {
      q.head<4>().normalize();
      for (int i = 4; i < 7; ++i) q[i] = unit(rng) - 0.5;
    }
    return q;
  }
  Eigen::VectorXd v(const MujocoPeer& peer) {
    Eigen::VectorXd v(peer.nv());
    for (int i = 0; i < v.size(); ++i) v[i] = unit(rng);
    return v;
  }
};

Eigen::Matrix3d rotation(const Eigen::VectorXd& q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
}

TEST(AtlasPeer, SizesFixedAndFloating) {
  MujocoPeer fixed(kAtlas, false);
  EXPECT_EQ(fixed.nq(), 30);
  EXPECT_EQ(fixed.nv(), 30);
  MujocoPeer floating(kAtlas, true);
  EXPECT_EQ(floating.nq(), 37);
  EXPECT_EQ(floating.nv(), 36);
  EXPECT_EQ(floating.joints().front().kind, PeerJoint::Kind::floating);
  EXPECT_EQ(floating.joint_map().front().q_robodyn, 0);
  EXPECT_EQ(floating.joint_map().back().v_robodyn, 35);
  // Fixed joints are merged: one MuJoCo body per moving joint, plus the world.
  EXPECT_EQ(floating.model()->nbody, 32);
}

TEST(AtlasPeer, TotalMassIsTheSumOfTheUrdfLinkMasses) {
  const auto facts = testing::read_urdf_facts(kAtlas);
  // Masses have at most 6 decimals and there are ~70 of them: sums agree to ~1e-13.
  MujocoPeer floating(kAtlas, true);
  EXPECT_NEAR(floating.total_mass(), facts.total_mass(), 1e-10);
  // With a fixed base the links welded to the world do not move and are not counted.
  double welded = 0;
  for (const auto& link : facts.welded_to(facts.root_link())) {
    if (facts.inertials.count(link)) welded += facts.inertials.at(link).mass;
  }
  EXPECT_GT(welded, 1.0);  // the pelvis
  MujocoPeer fixed(kAtlas, false);
  EXPECT_NEAR(fixed.total_mass(), facts.total_mass() - welded, 1e-10);
}

TEST(AtlasPeer, KeepsUrdfInertiasOfLinksThatAreNotMerged) {
  const auto facts = testing::read_urdf_facts(kAtlas);
  MujocoPeer peer(kAtlas, true);
  const mjModel* m = peer.model();
  std::set<std::string> has_fixed_children;
  for (const auto& j : facts.joints) {
    if (j.type == "fixed") has_fixed_children.insert(j.parent);
  }
  int checked = 0;
  for (const auto& [link, in] : facts.inertials) {
    const int b = mj_name2id(m, mjOBJ_BODY, link.c_str());
    if (b < 0 || has_fixed_children.count(link)) continue;  // merged, or absorbing others
    EXPECT_DOUBLE_EQ(m->body_mass[b], in.mass) << link;
    const Eigen::Vector3d ipos = Eigen::Map<const Eigen::Vector3d>(m->body_ipos + 3 * b);
    // MuJoCo stores the CoM as given (1e-14: printing-free copy of a decimal number).
    EXPECT_LT((ipos - in.com).norm(), 1e-14) << link;
    const double* iq = m->body_iquat + 4 * b;
    const Eigen::Matrix3d R = Eigen::Quaterniond(iq[0], iq[1], iq[2], iq[3]).toRotationMatrix();
    const Eigen::Matrix3d I =
        R * Eigen::Map<const Eigen::Vector3d>(m->body_inertia + 3 * b).asDiagonal() * R.transpose();
    // The peer diagonalizes the URDF inertia with Eigen's symmetric eigen solver (residual
    // ~1e-16 relative); entries are <= 0.2 kg m^2, so 1e-15 absolute is ~40 roundings.
    EXPECT_LT((I - in.inertia).cwiseAbs().maxCoeff(), 1e-15) << link << "\n"
                                                             << I << "\nvs\n"
                                                             << in.inertia;
    ++checked;
  }
  EXPECT_GE(checked, 20);  // most of Atlas's 31 moving links have no fixed children
}

// Spatial inertia of MuJoCo body b about the body origin, body axes: (mass, first moment,
// rotational inertia about the origin).
struct BodyInertia {
  double mass;
  Eigen::Vector3d h;
  Eigen::Matrix3d I;
};
BodyInertia body_inertia(const mjModel* m, int b) {
  const double* iq = m->body_iquat + 4 * b;
  const Eigen::Matrix3d R = Eigen::Quaterniond(iq[0], iq[1], iq[2], iq[3]).toRotationMatrix();
  const Eigen::Vector3d c = Eigen::Map<const Eigen::Vector3d>(m->body_ipos + 3 * b);
  const double mass = m->body_mass[b];
  const Eigen::Matrix3d Ic =
      R * Eigen::Map<const Eigen::Vector3d>(m->body_inertia + 3 * b).asDiagonal() * R.transpose();
  return {mass, mass * c,
          Ic + mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose())};
}

TEST(AtlasPeer, ExactInertiasAgreeWithMujocosOwnFusionToItsPrecision) {
  // MuJoCo fuses the fixed-joint links itself when exact_inertias is false: the peer's own
  // composition must agree with it, for every body, to MuJoCo's precision. MuJoCo's
  // eigen-decomposition is off by up to 1.3e-7 relative (Atlas's head, whose fused sensor
  // links make eigenvalues nearly equal; an independent composition agrees with the peer's
  // to 1e-15), hence 1e-6; a wrong transform or a missed link would be off by 1e-3 or more.
  MujocoPeer exact(kAtlas, true, {}, true);
  MujocoPeer own(kAtlas, true, {}, false);
  ASSERT_EQ(exact.model()->nbody, own.model()->nbody);
  double worst = 0;
  for (int b = 1; b < exact.model()->nbody; ++b) {
    const BodyInertia a = body_inertia(exact.model(), b), o = body_inertia(own.model(), b);
    EXPECT_NEAR(a.mass, o.mass, 1e-12 * o.mass) << b;
    EXPECT_LT((a.h - o.h).norm(), 1e-12 * (o.mass + o.h.norm())) << b;
    const double rel = (a.I - o.I).norm() / o.I.norm();
    worst = std::max(worst, rel);
    EXPECT_LT(rel, 1e-6) << mj_id2name(exact.model(), mjOBJ_BODY, b);
  }
  // And MuJoCo's own really is that coarse somewhere (else the override would be moot).
  EXPECT_GT(worst, 1e-12);
  RecordProperty("worst_relative_inertia_difference", std::to_string(worst));
}

class AtlasStates : public ::testing::TestWithParam<bool> {};

TEST_P(AtlasStates, MassMatrixSymmetricPositiveDefinite) {
  MujocoPeer peer(kAtlas, GetParam());
  Sampler s;
  for (int trial = 0; trial < 10; ++trial) {
    peer.set_state(s.q(peer), s.v(peer));
    const Eigen::MatrixXd M = peer.mass_matrix();
    // T^T M T is formed by two dense products: asymmetry is rounding, ~1e-16 * |M|.
    EXPECT_LT((M - M.transpose()).norm(), 1e-12 * M.norm());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  }
}

TEST_P(AtlasStates, InverseDynamicsOfForwardDynamicsReturnsTau) {
  MujocoPeer peer(kAtlas, GetParam());
  Sampler s;
  for (int trial = 0; trial < 10; ++trial) {
    peer.set_state(s.q(peer), s.v(peer));
    Eigen::VectorXd tau(peer.nv());
    for (int i = 0; i < tau.size(); ++i) tau[i] = 10 * s.normal(s.rng);
    const Eigen::VectorXd vdot = peer.forward_dynamics(tau);
    const Eigen::VectorXd back = peer.inverse_dynamics(vdot);
    // Forward dynamics solves with M (condition number ~1e5 for Atlas): the round trip
    // loses ~cond * 1e-16 relative, so 1e-9 relative to |tau| + |bias| is safe.
    const double scale = tau.norm() + peer.dynamics_bias().norm();
    EXPECT_LT((back - tau).norm(), 1e-9 * scale) << (back - tau).transpose();
    // and forward dynamics is M^-1 (tau - bias) with the peer's own M and bias.
    const Eigen::VectorXd expected = peer.mass_matrix().ldlt().solve(tau - peer.dynamics_bias());
    EXPECT_LT((vdot - expected).norm(), 1e-9 * expected.norm());
  }
}

TEST_P(AtlasStates, KineticEnergyIsHalfVMV) {
  MujocoPeer peer(kAtlas, GetParam());
  Sampler s;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd v = s.v(peer);
    peer.set_state(s.q(peer), v);
    const double ke = peer.kinetic_energy();  // MuJoCo's mj_energyVel, in its coordinates
    // Both are sums of ~1e3 terms of size ~10 J: agreement to 1e-12 relative.
    EXPECT_NEAR(0.5 * v.dot(peer.mass_matrix() * v), ke, 1e-12 * ke);
  }
}

TEST_P(AtlasStates, KineticEnergyFromBodyVelocities) {
  // An oracle that does not go through M: the sum over bodies of 1/2 m |v_c|^2 +
  // 1/2 w^T I w, with each body's CoM velocity and angular velocity from MuJoCo's velocity
  // kinematics, in the body's principal inertia frame (mj_objectVelocity on mjOBJ_BODY).
  MujocoPeer peer(kAtlas, GetParam());
  mjModel* m = peer.model();
  mjData* d = peer.data();
  Sampler s;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = s.q(peer), v = s.v(peer);
    peer.set_state(q, v);
    const double from_M = 0.5 * v.dot(peer.mass_matrix() * v);
    peer.to_mujoco_qpos(q, d->qpos);
    peer.to_mujoco_qvel(q, v, d->qvel);
    mj_forward(m, d);
    double sum = 0;
    for (int b = 1; b < m->nbody; ++b) {
      double twist[6];  // [w; v] of the CoM frame, in the CoM frame
      mj_objectVelocity(m, d, mjOBJ_BODY, b, twist, 1);
      sum +=
          0.5 * m->body_mass[b] * (twist[3] * twist[3] + twist[4] * twist[4] + twist[5] * twist[5]);
      for (int k = 0; k < 3; ++k) sum += 0.5 * m->body_inertia[3 * b + k] * twist[k] * twist[k];
    }
    // ~30 bodies, each a few dozen roundings of O(10) J terms: 1e-12 relative.
    EXPECT_NEAR(from_M, sum, 1e-12 * sum);
  }
}

INSTANTIATE_TEST_SUITE_P(FixedAndFloating, AtlasStates, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "floating" : "fixed"; });

TEST(AtlasPeer, FloatingVelocityIsThePelvisBodyTwist) {
  // robodyn's floating v = [omega; v] is the pelvis twist in the pelvis frame, which
  // MuJoCo computes itself from qvel through its kinematics (mj_objectVelocity, local).
  MujocoPeer peer(kAtlas, true);
  Sampler s;
  mjModel* m = peer.model();
  mjData* d = peer.data();
  const int pelvis = peer.body_id("pelvis");
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = s.q(peer), v = s.v(peer);
    peer.to_mujoco_qpos(q, d->qpos);
    peer.to_mujoco_qvel(q, v, d->qvel);
    mj_forward(m, d);
    double twist[6];
    mj_objectVelocity(m, d, mjOBJ_XBODY, pelvis, twist, 1);  // body frame, not CoM frame
    // MuJoCo goes through world-frame cvel and back: ~10 roundings of O(1) values.
    EXPECT_LT((Eigen::Map<Eigen::Matrix<double, 6, 1>>(twist) - v.head<6>()).norm(), 1e-13);
    // and the pelvis orientation and position are the ones q says.
    const Eigen::Matrix3d R = rotation(q);
    Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> xmat(d->xmat + 9 * pelvis);
    EXPECT_LT((xmat - R).norm(), 1e-14);
    EXPECT_LT((Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * pelvis) - q.segment<3>(4)).norm(),
              1e-15);
  }
}

TEST(AtlasPeer, ConversionsAreConsistentAndInvertible) {
  // Entries are O(1) and each conversion is a rotation and a cross product (a handful of
  // roundings of 1e-16), so 1e-14 is a safe bound; a swapped block would be O(1) off.
  MujocoPeer peer(kAtlas, true);
  Sampler s;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = s.q(peer), v = s.v(peer), w = s.v(peer);
    const Eigen::MatrixXd T = peer.velocity_map(q);
    // T is orthogonal (a permutation with a rotation block): T^T T = I to rounding.
    EXPECT_LT((T.transpose() * T - Eigen::MatrixXd::Identity(36, 36)).norm(), 1e-14);
    Eigen::VectorXd qvel(36), qacc(36), qfrc(36);
    peer.to_mujoco_qvel(q, v, qvel.data());
    EXPECT_LT((qvel - T * v).norm(), 1e-14);
    peer.to_mujoco_qacc(q, v, w, qacc.data());
    EXPECT_LT((peer.from_mujoco_qacc(q, v, qacc.data()) - w).norm(), 1e-14);
    peer.to_mujoco_force(q, w, qfrc.data());
    EXPECT_LT((qfrc - T * w).norm(), 1e-14);
    EXPECT_LT((peer.from_mujoco_force(q, qfrc.data()) - w).norm(), 1e-14);
    // Power is the same in both coordinate systems: tau . v = tau_mujoco . qvel.
    EXPECT_NEAR(w.dot(v), qfrc.dot(qvel), 1e-13);
    Eigen::VectorXd qpos(37);
    peer.to_mujoco_qpos(q, qpos.data());
    EXPECT_EQ(qpos.segment<3>(0), q.segment<3>(4));
    EXPECT_EQ(qpos.segment<4>(3), q.head<4>());
  }
}

TEST(AtlasPeer, FreeFallHasNoAngularAccelerationAndGravityInTheBodyFrame) {
  MujocoPeer peer(kAtlas, true);
  Sampler s;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = s.q(peer);
    peer.set_state(q, Eigen::VectorXd::Zero(peer.nv()));
    const Eigen::VectorXd vdot = peer.forward_dynamics(Eigen::VectorXd::Zero(peer.nv()));
    // With no joint forces and no velocity every body accelerates with g: the floating
    // joint's vdot is (0, R^T g) and the joints do not accelerate. Values are O(10); the
    // solve with M (cond ~1e5) leaves ~1e-10.
    Eigen::VectorXd expected = Eigen::VectorXd::Zero(peer.nv());
    expected.segment<3>(3) = rotation(q).transpose() * Eigen::Vector3d(0, 0, -kG);
    EXPECT_LT((vdot - expected).norm(), 1e-9) << vdot.head<6>().transpose();
  }
}

TEST(AtlasPeer, FloatingGravityBiasIsTheWrenchHoldingTheRobot) {
  // At v = 0 the floating joint's part of the bias is the wrench that holds the whole robot
  // against gravity, in the pelvis frame: torque (c - p) x (m g e_z), force m g e_z.
  MujocoPeer peer(kAtlas, true);
  Sampler s;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = s.q(peer);
    peer.set_state(q, Eigen::VectorXd::Zero(peer.nv()));
    const Eigen::VectorXd bias = peer.dynamics_bias();
    const Eigen::Matrix3d R = rotation(q);
    const Eigen::Vector3d up_force(0, 0, peer.total_mass() * kG);
    const Eigen::Vector3d lever = peer.center_of_mass() - q.segment<3>(4);
    // Forces ~1.7e3 N, torques ~1e3 N m: 1e-10 absolute is ~1e-13 relative.
    EXPECT_LT((bias.head<3>() - R.transpose() * lever.cross(up_force)).norm(), 1e-10);
    EXPECT_LT((bias.segment<3>(3) - R.transpose() * up_force).norm(), 1e-10);
  }
}

TEST(AtlasPeer, NamedJointOrderPermutesTheMassMatrix) {
  MujocoPeer reference(kAtlas, true);
  std::vector<PeerJoint> joints = reference.joints();
  std::mt19937 rng(7);
  std::shuffle(joints.begin() + 1, joints.end(), rng);
  joints.front().name = "pelvis_to_world";  // any name for the floating joint
  MujocoPeer shuffled(kAtlas, true, joints);
  ASSERT_EQ(shuffled.joints().front().name, "pelvis_to_world");
  // perm[i] = reference v index of shuffled v index i
  std::vector<int> perm(36);
  for (int i = 0; i < 6; ++i) perm[i] = i;
  for (std::size_t k = 1; k < joints.size(); ++k) {
    for (const auto& j : reference.joint_map()) {
      if (j.name == joints[k].name) perm[shuffled.joint_map()[k].v_robodyn] = j.v_robodyn;
    }
  }
  Sampler s;
  const Eigen::VectorXd q = s.q(reference), v = s.v(reference);
  Eigen::VectorXd qs(37), vs(36);
  qs.head<7>() = q.head<7>();
  for (int i = 0; i < 36; ++i) vs[i] = v[perm[i]];
  for (int i = 6; i < 36; ++i) qs[i + 1] = q[perm[i] + 1];
  reference.set_state(q, v);
  shuffled.set_state(qs, vs);
  const Eigen::MatrixXd M = reference.mass_matrix(), Ms = shuffled.mass_matrix();
  const Eigen::VectorXd c = reference.dynamics_bias(), cs = shuffled.dynamics_bias();
  // The same MuJoCo computation; only the order of summation in the T^T M T products may
  // differ, so agreement is to rounding (~1e-16 relative), while a wrong map is O(1) off.
  const double tol = 1e-13 * M.cwiseAbs().maxCoeff();
  for (int i = 0; i < 36; ++i) {
    EXPECT_NEAR(cs[i], c[perm[i]], 1e-13 * c.cwiseAbs().maxCoeff()) << i;
    for (int j = 0; j < 36; ++j) EXPECT_NEAR(Ms(i, j), M(perm[i], perm[j]), tol) << i << "," << j;
  }
}

TEST(AtlasPeer, BadJointListsAreRejectedWithNames) {
  MujocoPeer reference(kAtlas, false);
  auto joints = reference.joints();
  auto expect_error = [](const std::vector<PeerJoint>& list, const std::string& needle,
                         bool floating) {
    try {
      MujocoPeer peer(kAtlas, floating, list);
      ADD_FAILURE() << "no error for " << needle;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  auto unknown = joints;
  unknown[3].name = "l_arm_shoulder";
  expect_error(unknown, "no moving joint named 'l_arm_shoulder'", false);
  auto missing = joints;
  const std::string dropped = missing.back().name;
  missing.pop_back();
  expect_error(missing, "MuJoCo joint '" + dropped + "' is not in robodyn's list", false);
  auto kind = joints;
  kind[0].kind = PeerJoint::Kind::prismatic;
  expect_error(kind, "joint '" + kind[0].name + "' is prismatic in robodyn", false);
  auto twice = joints;
  twice[1] = twice[0];
  expect_error(twice, "listed twice", false);
  expect_error(joints, "no floating joint is listed first", true);
}

TEST(AtlasPeer, BadStatesAreRejected) {
  MujocoPeer peer(kAtlas, true);
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(36);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(37);
  q[0] = 1;
  EXPECT_NO_THROW(peer.set_state(q, v));
  EXPECT_THROW(peer.set_state(Eigen::VectorXd::Zero(36), v), Error);
  EXPECT_THROW(peer.set_state(q, Eigen::VectorXd::Zero(37)), Error);
  Eigen::VectorXd unnormalized = q;
  unnormalized[0] = 2;
  try {
    peer.set_state(unnormalized, v);
    ADD_FAILURE() << "accepted a quaternion of norm 2";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("norm 2"), std::string::npos) << e.what();
  }
  Eigen::VectorXd nan = q;
  nan[10] = std::nan("");
  EXPECT_THROW(peer.set_state(nan, v), Error);
  EXPECT_THROW(peer.inverse_dynamics(Eigen::VectorXd::Zero(5)), Error);
}

TEST(AtlasPeer, BadFilesGiveErrorsWithMujocosMessage) {
  EXPECT_THROW(MujocoPeer("no/such/file.urdf", false), Error);
  const auto dir = std::filesystem::path(::testing::TempDir()) / "mujoco_peer_bad_urdf";
  std::filesystem::create_directories(dir);
  const auto path = (dir / "bad.urdf").string();
  {
    std::ofstream out(path);
    out << "<robot name=\"r\"><link name=\"a\"/>\n"
           "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"ghost\"/>"
           "</joint></robot>\n";
  }
  try {
    MujocoPeer peer(path, false);
    ADD_FAILURE() << "accepted a joint to a missing link";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("MuJoCo"), std::string::npos) << what;
    EXPECT_NE(what.find("parent or child missing"), std::string::npos) << what;
  }
  {
    std::ofstream out(path);
    out << "<robot name=\"r\"><link name=\"a\">\n</robot>\n";
  }
  try {
    MujocoPeer peer(path, false);
    ADD_FAILURE() << "accepted malformed XML";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace robodyn::peers
