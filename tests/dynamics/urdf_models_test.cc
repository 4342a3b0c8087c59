// Dynamics of the shipped URDF models: Atlas's sizes and mass, and the Acrobot against the
// closed-form double-pendulum dynamics (Underactuated Robotics, ch. 3; RBD.jl's oracle).
#include <gtest/gtest.h>

#include <cmath>

#include "dynamics_test_util.h"
#include "robodyn/model/urdf_mechanism.h"
#include "models_dir.h"

namespace robodyn {
namespace {

const std::string kModels = ROBODYN_MODELS_DIR;

TEST(AtlasModel, FloatingBaseWithMergedFixedJointsHas37By36Coordinates) {
  UrdfMechanismOptions options;
  options.floating = true;
  const Mechanism atlas = mechanism_from_urdf(kModels + "/atlas/atlas.urdf", options);
  EXPECT_EQ(atlas.nq(), 37);
  EXPECT_EQ(atlas.nv(), 36);
  EXPECT_EQ(atlas.num_joints(), 31);
  EXPECT_EQ(atlas.q_names().front(), "pelvis_to_world_qw");
  EXPECT_EQ(atlas.v_names()[5], "pelvis_to_world_vz");
  // The merged links survive as frames and their geometry moved to the host body.
  const FrameId camera = atlas.find_frame("r_situational_awareness_camera_optical_frame");
  EXPECT_EQ(atlas.body(atlas.frame(camera).body).name, "utorso");
  // Total mass = sum of the URDF masses (merging conserves mass): 70 links' <mass> summed.
  const UrdfDocument doc = parse_urdf_file(kModels + "/atlas/atlas.urdf");
  double sum = 0;
  for (const auto& l : doc.links) sum += l.inertial ? l.inertial->mass : 0.0;
  EXPECT_NEAR(atlas.total_mass(), sum, 1e-12);
  EXPECT_GT(sum, 100.0);
  // 12 zero-radius collision spheres on the feet.
  int points = 0;
  for (const Collision& c : atlas.collisions())
    if (const auto* s = std::get_if<SphereGeometry>(&c.geometry); s && s->radius == 0.0) ++points;
  EXPECT_EQ(points, 12);
}

TEST(AtlasModel, FixedBaseHas30Coordinates) {
  const Mechanism atlas = mechanism_from_urdf(kModels + "/atlas/atlas.urdf");
  EXPECT_EQ(atlas.nq(), 30);
  EXPECT_EQ(atlas.nv(), 30);
  const Mechanism unmerged = mechanism_from_urdf(kModels + "/atlas/atlas.urdf",
                                                 {.floating = false, .merge_fixed_joints = false});
  EXPECT_EQ(unmerged.num_bodies(), 71);  // 70 links + the world
  EXPECT_EQ(unmerged.nv(), 30);
}

TEST(AcrobotModel, MatchesClosedFormDoublePendulum) {
  const Mechanism acrobot = mechanism_from_urdf(kModels + "/rbd_test_urdf/Acrobot.urdf");
  ASSERT_EQ(acrobot.nv(), 2);
  // Parameters read off Acrobot.urdf: axes y; upper link m1 = 1, CoM at z = −0.5, Iyy = 0.083
  // about its CoM; elbow 1 m below the shoulder; lower link m2 = 1, CoM at z = −1, Iyy = 0.33.
  const double m1 = 1, m2 = 1, l1 = 1, lc1 = 0.5, lc2 = 1, g = 9.81;
  const double I1 = 0.083 + m1 * lc1 * lc1, I2 = 0.33 + m2 * lc2 * lc2;  // about the joints
  MechanismState<double> state(acrobot);
  DynamicsResult<double> result(acrobot);
  std::mt19937 rng(4);
  for (int trial = 0; trial < 10; ++trial) {
    set_random_state(state, rng);
    const double q1 = state.q()[0], q2 = state.q()[1], v1 = state.v()[0], v2 = state.v()[1];
    const double c2 = std::cos(q2), s2 = std::sin(q2);
    Eigen::Matrix2d M;
    M << I1 + I2 + m2 * l1 * l1 + 2 * m2 * l1 * lc2 * c2, I2 + m2 * l1 * lc2 * c2,
        I2 + m2 * l1 * lc2 * c2, I2;
    Eigen::Matrix2d C;
    C << -2 * m2 * l1 * lc2 * s2 * v2, -m2 * l1 * lc2 * s2 * v2, m2 * l1 * lc2 * s2 * v1, 0;
    // Positive angles rotate about +y; with links hanging along −z, gravity pulls toward 0.
    const Eigen::Vector2d G(m1 * g * lc1 * std::sin(q1) + m2 * g * (l1 * std::sin(q1) + lc2 * std::sin(q1 + q2)),
                            m2 * g * lc2 * std::sin(q1 + q2));
    mass_matrix_and_bias(state, result);
    EXPECT_LT((result.mass_matrix - M).norm(), 1e-12);
    EXPECT_LT((result.bias - (C * state.v() + G)).norm(), 1e-12);
  }
}

TEST(UrdfMechanism, PhysicallyInvalidInertiaNamesLinkAndLine) {
  const std::string xml = R"(<robot name="r">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="1"/>
      <inertia ixx="1" iyy="1" izz="3" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/></joint>
</robot>)";
  try {
    mechanism_from_urdf_document(parse_urdf_string(xml, "bad.urdf"), {.strict = true});
    FAIL() << "expected an error";
  } catch (const UrdfError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(std::string(e.what()).find("bad.urdf:4: <link name=\"arm\">"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("triangle inequality"), std::string::npos) << e.what();
  }
  // Lenient mode (the default) loads it with a warning.
  const Mechanism m = mechanism_from_urdf_document(parse_urdf_string(xml, "bad.urdf"));
  ASSERT_EQ(m.warnings().size(), 1u);
}

TEST(UrdfMechanism, MasslessLinkOnFixedJointLoads) {
  const std::string xml = R"(<robot name="r">
  <link name="base"/>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="tool_point"/>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/></joint>
  <joint name="tool" type="fixed"><parent link="arm"/><child link="tool_point"/><origin xyz="0 0 1"/></joint>
</robot>)";
  const Mechanism m = mechanism_from_urdf_document(parse_urdf_string(xml, "ok.urdf"));
  EXPECT_EQ(m.nv(), 1);
  EXPECT_EQ(m.frame(m.find_frame("tool_point")).X_BF.p.z(), 1.0);
  // A massless leaf on a moving joint is singular: an error with strict, else a warning.
  const std::string bad = R"(<robot name="r"><link name="base"/><link name="arm"/>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/></joint></robot>)";
  EXPECT_THROW(mechanism_from_urdf_document(parse_urdf_string(bad, "bad.urdf"), {.strict = true}), UrdfError);
  EXPECT_EQ(mechanism_from_urdf_document(parse_urdf_string(bad, "bad.urdf")).warnings().size(), 1u);
}

TEST(Lookup, UnknownNamesListClosest) {
  const Mechanism atlas = mechanism_from_urdf(kModels + "/atlas/atlas.urdf", {.floating = true});
  try {
    atlas.find_body("l_fot");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("closest: l_foot"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace robodyn

namespace robodyn {
namespace {

TEST(AtlasModel, MergedAndUnmergedFixedJointsGiveTheSameDynamics) {
  // Fixed joints carry no coordinates, so both mechanisms share q and v; merging must not
  // change M or c (1e-10: O(100) entries, sums reordered by the merge).
  const std::string path = kModels + "/atlas/atlas.urdf";
  const Mechanism merged = mechanism_from_urdf(path, {.floating = true});
  const Mechanism kept = mechanism_from_urdf(path, {.floating = true, .merge_fixed_joints = false});
  ASSERT_EQ(merged.nv(), kept.nv());
  ASSERT_EQ(merged.v_names(), kept.v_names());
  MechanismState<double> a(merged), b(kept);
  DynamicsResult<double> ra(merged), rb(kept);
  std::mt19937 rng(8);
  set_random_state(a, rng);
  b.set_q(a.q());
  b.set_v(a.v());
  mass_matrix_and_bias(a, ra);
  mass_matrix_and_bias(b, rb);
  EXPECT_LT((ra.mass_matrix - rb.mass_matrix).norm(), 1e-10);
  EXPECT_LT((ra.bias - rb.bias).norm(), 1e-10);
  forward_dynamics_aba(b, rb, ra.bias);
  forward_dynamics_cholesky(a, ra, ra.bias);
  EXPECT_LT((ra.vdot - rb.vdot).norm(), 1e-9);
}

TEST(MechanismStateStages, SettingQOrVNeverLeavesStaleCaches) {
  const Mechanism atlas = mechanism_from_urdf(kModels + "/atlas/atlas.urdf", {.floating = true});
  MechanismState<double> state(atlas);
  const BodyId foot = atlas.find_body("l_foot");
  const Vec3<double> p0 = state.X_WB(foot).p;
  state.mutable_q()[6] += 0.25;  // raise the pelvis
  EXPECT_NEAR(state.X_WB(foot).p.z() - p0.z(), 0.25, 1e-12);
  EXPECT_NEAR(kinetic_energy(state), 0.0, 0.0);
  state.mutable_v()[5] = 1.0;  // pelvis moving up at 1 m/s (body frame = world at identity)
  EXPECT_NEAR(center_of_mass_velocity(state).z(), 1.0, 1e-12);
  VecX<double> q = state.q();
  q[6] = 0.0;
  state.set_q(q);
  EXPECT_NEAR(state.X_WB(foot).p.z(), p0.z() - 0.0, 1e-12);
  EXPECT_THROW(state.set_q(VecX<double>::Zero(3)), Error);
}

}  // namespace
}  // namespace robodyn
