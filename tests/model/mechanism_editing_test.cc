// Mechanism editing, structure and errors (the dynamics equivalences are in
// tests/dynamics/loop_editing_test.cc): each edit leaves the original untouched, names come
// through, bad names fail with the closest ones, and the state maps copy or compute what
// they should.
#include <gtest/gtest.h>

#include <functional>

#include "robodyn/common/error.h"
#include "robodyn/model/mechanism_editing.h"
#include "robodyn/model/random_mechanism.h"
#include "robodyn/model/urdf_mechanism.h"
#include "models_dir.h"

namespace robodyn {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

Mechanism arm() {
  using J = JointType;
  return random_tree_mechanism({J::revolute, J::revolute, J::prismatic, J::revolute}, 7);
}

Mechanism cart() {
  MechanismBuilder b("cart");
  const BodyId c = b.add_body("cart", SpatialInertia<double>::from_com(10, {0, 0, 0.1}, Mat3<double>::Identity()));
  JointSpec s;
  s.name = "rail";
  s.type = JointType::prismatic;
  s.child = c;
  s.axis = Vec3<double>::UnitX();
  b.add_joint(s);
  return b.build();
}

TEST(MechanismEditing, RebuildingAnUnchangedDraftIsTheSameMechanism) {
  const Mechanism m = arm();
  StateMap map;
  const Mechanism same = replace_joint(m, m.joint(1).name, m.joint(1).type, std::nullopt, &map);
  ASSERT_EQ(same.num_bodies(), m.num_bodies());
  for (int b = 0; b < m.num_bodies(); ++b) {
    EXPECT_EQ(same.body(b).name, m.body(b).name);
    EXPECT_EQ(same.parent_body(b), m.parent_body(b));
  }
  EXPECT_EQ(same.q_names(), m.q_names());
  EXPECT_TRUE(map.undetermined_joints().empty());
}

TEST(MechanismEditing, AttachPrefixesNamesAndKeepsTheOriginals) {
  const Mechanism base = cart(), tool = arm();
  AttachOptions o;
  o.X_BW.p = Vec3<double>(0, 0, 0.2);
  o.prefix = "arm/";
  StateMap map;
  const Mechanism both = attach(base, "cart", tool, o, &map);
  EXPECT_EQ(both.num_bodies(), base.num_bodies() + tool.num_bodies() - 1);
  EXPECT_EQ(both.nv(), base.nv() + tool.nv());
  EXPECT_EQ(both.body(both.find_body("arm/" + tool.body(1).name)).name, "arm/" + tool.body(1).name);
  EXPECT_EQ(both.parent_body(both.find_body("arm/" + tool.body(1).name)), both.find_body("cart"));
  EXPECT_EQ(base.num_bodies(), 2);  // untouched
  EXPECT_EQ(tool.body(1).name.rfind("arm/", 0), std::string::npos);
  // The map stacks the two states: every coordinate is copied.
  VecX<double> q(base.nq() + tool.nq()), v(base.nv() + tool.nv()), q2, v2;
  for (int i = 0; i < q.size(); ++i) q[i] = 0.1 * (i + 1);
  v = q;
  map.apply(q, v, q2, v2);
  EXPECT_TRUE(map.undetermined_joints().empty());
  EXPECT_DOUBLE_EQ(q2[both.joint(both.find_joint("rail")).q_index], q[0]);
  EXPECT_DOUBLE_EQ(q2[both.joint(both.find_joint("arm/" + tool.joint(2).name)).q_index], q[1 + 2]);
}

TEST(MechanismEditing, AttachKeepsTheChildsMimicCouplingsUnderTheirNewNames) {
  const Mechanism gripper = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/gripper/mimic_gripper.urdf");
  ASSERT_FALSE(gripper.mimic_joints().empty());
  AttachOptions o;
  o.prefix = "hand/";
  const Mechanism both = attach(cart(), "cart", gripper, o);
  ASSERT_EQ(both.mimic_joints().size(), gripper.mimic_joints().size());
  for (size_t i = 0; i < gripper.mimic_joints().size(); ++i) {
    const MimicJoint& was = gripper.mimic_joints()[i];
    const MimicJoint& is = both.mimic_joints()[i];
    EXPECT_EQ(is.joint, "hand/" + was.joint);
    EXPECT_EQ(is.mimicked, "hand/" + was.mimicked);
    EXPECT_EQ(both.joint(is.joint_id).name, is.joint);
    EXPECT_EQ(both.joint(is.mimicked_id).name, is.mimicked);
    EXPECT_EQ(is.multiplier, was.multiplier);
    EXPECT_EQ(is.offset, was.offset);
  }
}

TEST(MechanismEditing, AttachReportsClashesAndMissingBodies) {
  const Mechanism base = arm(), tool = arm();
  EXPECT_NE(error_of([&] { attach(base, base.body(1).name, tool); }).find("already used"), std::string::npos);
  const std::string msg = error_of([&] { attach(base, "bodyy_1", tool, {.prefix = "t_"}); });
  EXPECT_NE(msg.find("attach: unknown body 'bodyy_1'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("closest: " + base.body(1).name), std::string::npos) << msg;
  EXPECT_NE(error_of([&] { attach(base, base.body(1).name, tool, {.prefix = "t_", .root_joint_type = JointType::fixed}); })
                .find("exactly one joint from the world"),
            std::string::npos);
}

TEST(MechanismEditing, RemoveJointDropsTheSubtreeOrCutsIt) {
  const Mechanism m = arm();
  const int j = m.num_joints() - 1;
  const Mechanism cut = remove_joint(m, m.joint(j).name, JointRemoval::subtree);
  EXPECT_LT(cut.num_bodies(), m.num_bodies());
  EXPECT_THROW(cut.find_body(m.body(m.joint(j).child).name), Error);
  const Mechanism loop = remove_joint(m, m.joint(j).name, JointRemoval::loop_joint);
  EXPECT_EQ(loop.num_bodies(), m.num_bodies());
  ASSERT_EQ(loop.loop_joints().size(), 1u);
  EXPECT_EQ(loop.loop_joints()[0].name, m.joint(j).name);
  EXPECT_EQ(loop.joint(loop.find_joint(m.body(m.joint(j).child).name + "_to_world")).type, JointType::floating);
  EXPECT_NE(error_of([&] { remove_joint(m, "nope"); }).find("remove_joint: unknown joint 'nope'"), std::string::npos);
}

TEST(MechanismEditing, ReplaceJointChangesOnlyTheType) {
  const Mechanism m = arm();
  StateMap map;
  const Mechanism r = replace_joint(m, m.joint(0).name, JointType::fixed, std::nullopt, &map);
  EXPECT_EQ(r.nv(), m.nv() - 1);
  EXPECT_EQ(r.joint(0).type, JointType::fixed);
  EXPECT_EQ(m.joint(0).type, JointType::revolute);
  EXPECT_TRUE(map.undetermined_joints().empty());  // a fixed joint has nothing to determine
  const Mechanism p = replace_joint(m, m.joint(0).name, JointType::prismatic, Vec3<double>::UnitZ(), &map);
  EXPECT_EQ(map.undetermined_joints(), std::vector<std::string>{m.joint(0).name});
}

TEST(MechanismEditing, SubmechanismKeepsTheSubtreeWithItsRootAsWorld) {
  const Mechanism base = cart(), tool = arm();
  const Mechanism both = attach(base, "cart", tool, {.prefix = "a_"});
  const Mechanism back = submechanism(both, "cart");
  EXPECT_EQ(back.num_bodies(), tool.num_bodies());
  EXPECT_EQ(back.nv(), tool.nv());
  EXPECT_EQ(back.frame(back.find_frame("cart")).body, 0);
  EXPECT_NE(error_of([&] { submechanism(both, "world"); }).find("not the world"), std::string::npos);
}

TEST(MechanismEditing, MaximalCoordinatesGiveEveryBodyAFloatingJoint) {
  const Mechanism m = arm();
  const Mechanism mc = maximal_coordinates(m);
  EXPECT_EQ(mc.num_joints(), m.num_joints());
  for (const Joint& j : mc.joints()) {
    EXPECT_EQ(j.type, JointType::floating);
    EXPECT_EQ(j.parent, 0);
  }
  EXPECT_EQ(mc.loop_joints().size(), static_cast<size_t>(m.num_joints()));
}

TEST(MechanismEditing, MaximalCoordinatesStateMapIsForwardKinematics) {
  const Mechanism m = arm();
  StateMap map;
  const Mechanism mc = maximal_coordinates(m, &map);
  VecX<double> q(m.nq()), v(m.nv()), q2, v2;
  for (int i = 0; i < q.size(); ++i) q[i] = 0.3 - 0.2 * i, v[i] = 0.5 + 0.1 * i;
  map.apply(q, v, q2, v2);
  std::vector<Transform<double>> X1, X2;
  std::vector<Motion<double>> V1, V2;
  body_poses_and_twists(m, q, v, X1, V1);
  body_poses_and_twists(mc, q2, v2, X2, V2);
  for (int b = 1; b < m.num_bodies(); ++b) {
    const int b2 = mc.find_body(m.body(b).name);
    EXPECT_LT((X1[b].R - X2[b2].R).norm(), 1e-12);
    EXPECT_LT((X1[b].p - X2[b2].p).norm(), 1e-12);
    EXPECT_LT((V1[b].vector() - V2[b2].vector()).norm(), 1e-12);
  }
  EXPECT_THROW(map.apply(q.head(2), v, q2, v2), Error);
}

TEST(MechanismEditing, RerootedBodiesKeepTheirWorldPosesUpToTheirNewFrames) {
  const Mechanism m = random_tree_mechanism({JointType::revolute, JointType::prismatic, JointType::revolute,
                                             JointType::revolute},
                                            11, /*floating_root=*/true);
  const std::string leaf = m.body(m.num_bodies() - 1).name;
  StateMap map;
  const Mechanism r = reroot(m, leaf, &map);
  EXPECT_EQ(r.nv(), m.nv());
  EXPECT_EQ(r.joint(0).child, r.find_body(leaf));
  EXPECT_TRUE(map.undetermined_joints().empty());
  // Momentum-free check: total mass and body set unchanged.
  EXPECT_NEAR(r.total_mass(), m.total_mass(), 1e-12);
  std::vector<Transform<double>> X1, X2;
  std::vector<Motion<double>> V1, V2;
  VecX<double> q(m.nq()), v(m.nv()), q2, v2;
  q.setZero();
  q[0] = 1;
  for (int i = 7; i < q.size(); ++i) q[i] = 0.4 * i - 2;
  for (int i = 0; i < v.size(); ++i) v[i] = 0.2 * i - 0.7;
  map.apply(q, v, q2, v2);
  body_poses_and_twists(m, q, v, X1, V1);
  body_poses_and_twists(r, q2, v2, X2, V2);
  const int b1 = m.find_body(leaf), b2 = r.find_body(leaf);  // the new root keeps its frame
  EXPECT_LT((X1[b1].p - X2[b2].p).norm(), 1e-12);
  for (int b = 1; b < m.num_bodies(); ++b)  // twists are frame-independent (world, about the origin)
    EXPECT_LT((V1[b].vector() - V2[r.find_body(m.body(b).name)].vector()).norm(), 1e-12) << m.body(b).name;
  EXPECT_NE(error_of([&] { reroot(m, "nobody"); }).find("reroot: unknown body"), std::string::npos);
}

TEST(MechanismEditing, LoopJointNamingAMissingLinkIsAnUrdfError) {
  const std::string urdf = R"(<robot name="r">
  <link name="a"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="b"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="ab" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
  <loop_joint name="loop" type="continuous"><axis xyz="0 0 1"/>
    <link1 link="a" rpy="0 0 0" xyz="0 0 0"/><link2 link="bee" rpy="0 0 0" xyz="0 0 0"/></loop_joint>
</robot>)";
  const std::string msg = error_of([&] { mechanism_from_urdf_document(parse_urdf_string(urdf, "loop.urdf")); });
  EXPECT_NE(msg.find("bee"), std::string::npos) << msg;
  EXPECT_NE(msg.find("loop.urdf:5:"), std::string::npos) << msg;  // the <loop_joint> line
}

}  // namespace
}  // namespace robodyn
