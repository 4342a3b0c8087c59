// URDF <mimic> joints as holonomic coupling constraints (dynamics/mimic_constraints.h): the
// gripper's fingers stay coupled through a simulation; the constrained dynamics of the
// mimicking model equal the dynamics obtained by eliminating the mimicking coordinates by hand
// (q = G q_r + g, M_r = Gᵀ M G, c_r = Gᵀ c, τ_r = Gᵀ τ) and, for two vertical fingers, the closed
// form; bad <mimic> elements are refused with the joint's name.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "models_dir.h"
#include "robodyn/dynamics/dynamics.h"
#include "robodyn/dynamics/loop_constraints.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/simulate.h"

namespace robodyn {
namespace {

Mechanism gripper() { return mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/gripper/mimic_gripper.urdf"); }

// Reduced coordinates [wrist, left finger, left tip]: the right finger follows the left one
// (multiplier 1), the right tip the left tip (0.5, offset 0.1).
struct Elimination {
  explicit Elimination(const Mechanism& m) : G(MatX<double>::Zero(m.nv(), 3)), g(VecX<double>::Zero(m.nq())) {
    const char* follows[][2] = {{"wrist", "wrist"}, {"left_finger_joint", "left_finger_joint"},
                                {"right_finger_joint", "left_finger_joint"}, {"left_tip_joint", "left_tip_joint"},
                                {"right_tip_joint", "left_tip_joint"}};
    const std::string reduced[] = {"wrist", "left_finger_joint", "left_tip_joint"};
    for (const auto& [joint, leader] : follows) {
      const int r = static_cast<int>(std::find(std::begin(reduced), std::end(reduced), leader) - std::begin(reduced));
      const bool tip = std::string(joint) == "right_tip_joint";
      G(m.joint(m.find_joint(joint)).v_index, r) = tip ? 0.5 : 1.0;
      if (tip) g[m.joint(m.find_joint(joint)).q_index] = 0.1;
    }
  }
  MatX<double> G;  // revolute and prismatic only: q̇ = v, so q = G q_r + g and v = G v_r
  VecX<double> g;
};

TEST(MimicJoints, ReadFromUrdfWithTheirParameters) {
  const Mechanism m = gripper();
  ASSERT_EQ(m.mimic_joints().size(), 2u);
  const MimicJoint& tip = m.mimic_joints()[1];
  EXPECT_EQ(tip.joint, "right_tip_joint");
  EXPECT_EQ(tip.mimicked, "left_tip_joint");
  EXPECT_EQ(tip.multiplier, 0.5);
  EXPECT_EQ(tip.offset, 0.1);
  EXPECT_EQ(m.joint(tip.mimicked_id).name, "left_tip_joint");
  EXPECT_EQ(num_loop_constraints(m), 2);
  EXPECT_EQ(m.nv(), 5);  // the mimicking joints keep their coordinates
}

TEST(MimicJoints, ConstrainedDynamicsEqualTheHandEliminatedOnes) {
  const Mechanism m = gripper();
  const Elimination elim(m);
  MechanismState<double> state(m);
  DynamicsResult<double> result(m);
  ConstrainedDynamicsWorkspace<double> w(m);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::Vector3d q_r(u(rng), 0.02 + 0.02 * u(rng), u(rng)), v_r(u(rng), 0.1 * u(rng), u(rng));
    state.set_q(elim.G * q_r + elim.g);
    state.set_v(elim.G * v_r);
    VecX<double> tau(m.nv());
    for (int i = 0; i < m.nv(); ++i) tau[i] = u(rng);
    mass_matrix_and_bias(state, result);
    const MatX<double> M_r = elim.G.transpose() * result.mass_matrix * elim.G;
    const VecX<double> c_r = elim.G.transpose() * result.bias, tau_r = elim.G.transpose() * tau;
    const VecX<double> vdot_r = M_r.llt().solve(tau_r - c_r);
    constrained_forward_dynamics(state, result, tau, w);
    EXPECT_LT((result.vdot - elim.G * vdot_r).norm(), 1e-10 * (1 + vdot_r.norm())) << result.vdot.transpose();
    // τ of the mimicking model at that motion, projected, is the reduced model's τ_r; the
    // constraint forces do no work along the reduced coordinates (Gᵀ Kᵀ = 0).
    VecX<double> id(m.nv());
    inverse_dynamics(state, result, VecX<double>(elim.G * vdot_r), id);
    EXPECT_LT((elim.G.transpose() * id - (M_r * vdot_r + c_r)).norm(), 1e-12);
    EXPECT_LT((elim.G.transpose() * id - tau_r).norm(), 1e-10);
    EXPECT_LT((w.K * elim.G).norm(), 1e-15);
  }
}

// Two fingers sliding vertically on a fixed base, the right one mimicking the left along −z:
// M_r = m_l + m_r, c_r = (m_l − m_r) g, and the right finger's acceleration equals the left's.
TEST(MimicJoints, VerticalFingersMatchTheClosedForm) {
  const std::string urdf = R"(<robot name="fingers">
    <link name="base"/>
    <link name="left"><inertial><mass value="0.3"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <link name="right"><inertial><mass value="0.2"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <joint name="l" type="prismatic"><parent link="base"/><child link="left"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
    <joint name="r" type="prismatic"><parent link="base"/><child link="right"/><axis xyz="0 0 -1"/><limit lower="-1" upper="1" effort="10" velocity="1"/><mimic joint="l"/></joint>
  </robot>)";
  const Mechanism m = mechanism_from_urdf_document(parse_urdf_string(urdf, "fingers.urdf", {}));
  MechanismState<double> state(m);
  state.set_zero();
  DynamicsResult<double> result(m);
  VecX<double> lambda;
  const VecX<double> tau = Eigen::Vector2d(2.0, 0.5);
  constrained_forward_dynamics(state, result, tau, lambda);
  const double expected = (2.0 + 0.5 - (0.3 - 0.2) * 9.81) / (0.3 + 0.2);
  EXPECT_NEAR(result.vdot[0], expected, 1e-12);
  EXPECT_NEAR(result.vdot[1], expected, 1e-12);
}

TEST(MimicJoints, FingersStayCoupledThroughASimulation) {
  const Mechanism m = gripper();
  const Elimination elim(m);
  MechanismState<double> state(m);
  state.set_q(elim.G * Eigen::Vector3d(0.8, 0.02, -0.3) + elim.g);
  state.set_v(elim.G * Eigen::Vector3d(0.0, 0.05, 1.0));
  SimulationOptions<double> options;
  double worst = 0.0, swing = 0.0;
  options.on_sample = [&](double, MechanismState<double>& s) {
    const VecX<double>& q = s.q();
    const auto at = [&](const char* j) { return q[m.joint(m.find_joint(j)).q_index]; };
    worst = std::max({worst, std::abs(at("right_finger_joint") - at("left_finger_joint")),
                      std::abs(at("right_tip_joint") - 0.5 * at("left_tip_joint") - 0.1)});
    swing = std::max(swing, std::abs(at("wrist") - 0.8));
    return true;
  };
  const SimulationResult<double> r = simulate<double>(state, 2.0, nullptr, options);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_GE(r.trajectory.size(), 200);
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(swing, 0.5);  // the wrist did swing: the coupling held on a moving mechanism
}

TEST(MimicJoints, BadMimicsAreRefusedNamingTheJoint) {
  auto build = [](const std::string& mimic_of_r, const char* r_type) {
    const std::string urdf = std::string(R"(<robot name="x"><link name="a"/>
      <link name="b"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
      <link name="c"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
      <joint name="p" type="revolute"><parent link="a"/><child link="b"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
      <joint name="r" type=")") + r_type + R"("><parent link="b"/><child link="c"/><limit lower="-1" upper="1" effort="1" velocity="1"/>)" +
                             mimic_of_r + "</joint></robot>";
    try {
      mechanism_from_urdf_document(parse_urdf_string(urdf, "x.urdf", {}));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(build(R"(<mimic joint="p" multiplier="2"/>)", "revolute"), "");
  EXPECT_NE(build(R"(<mimic joint="p"/>)", "planar").find("mimic joint 'r': joint 'r' is planar"), std::string::npos)
      << build(R"(<mimic joint="p"/>)", "planar");
  EXPECT_NE(build(R"(<mimic joint="r"/>)", "revolute").find("mimic joint 'r' mimics itself"), std::string::npos);
}

}  // namespace
}  // namespace robodyn
