// What the URDF reader keeps: defaults, rpy rotations, limits, mimic, materials, warnings,
// the topological order, and the checks beyond the error classes of urdf_errors_test.cc.
#include <cmath>
#include <random>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "robodyn/model/urdf_parser.h"

namespace robodyn {
namespace {

UrdfDocument parse(const std::string& xml) {
  UrdfParseOptions options;
  options.use_package_path_environment = false;
  return parse_urdf_string(xml, "t.urdf", options);
}

std::string error_of(const std::string& xml) {
  try {
    parse(xml);
  } catch (const UrdfError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(UrdfParser, RpyIsRzRyRx) {
  // Independent construction from Eigen's angle-axis rotations, for seeded random angles.
  // Both sides multiply the same sines and cosines in a different order: rounding differences
  // are a few ulps of numbers ≤ 1, so 1e-14 is ample while any convention mix-up is O(1).
  std::mt19937 random(20261213);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d rpy(angle(random), angle(random), angle(random));
    const Eigen::Matrix3d expected = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                                      Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                                      Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                                         .toRotationMatrix();
    EXPECT_LT((rotation_from_rpy(rpy) - expected).cwiseAbs().maxCoeff(), 1e-14) << rpy.transpose();
  }
  // yaw = 90°: the child's x axis is the parent's y axis (exact up to cos(π/2) ≈ 6e-17).
  UrdfPose pose;
  pose.rpy = Eigen::Vector3d(0, 0, M_PI / 2);
  EXPECT_LT((pose.rotation() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
}

TEST(UrdfParser, DefaultsAndNormalizedAxis) {
  const UrdfDocument d = parse(R"(<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <link name="d"/>
  <joint name="no_origin_no_axis" type="revolute"><parent link="a"/><child link="b"/></joint>
  <joint name="long_axis" type="prismatic">
    <parent link="b"/><child link="c"/>
    <origin xyz="1 2 3"/>
    <axis xyz="0 0 -2"/>
    <limit upper="0.5"/>
  </joint>
  <joint name="fixed_zero_axis" type="fixed"><parent link="c"/><child link="d"/><axis xyz="0 0 0"/></joint>
</robot>)");
  ASSERT_EQ(d.joints.size(), 3u);
  EXPECT_EQ(d.joints[0].origin.xyz, Eigen::Vector3d::Zero());
  EXPECT_EQ(d.joints[0].origin.rpy, Eigen::Vector3d::Zero());
  EXPECT_EQ(d.joints[0].axis, Eigen::Vector3d(1, 0, 0));
  EXPECT_FALSE(d.joints[0].limits.lower || d.joints[0].limits.upper || d.joints[0].limits.effort ||
               d.joints[0].limits.velocity);
  EXPECT_EQ(d.joints[0].dynamics.damping, 0.0);
  EXPECT_FALSE(d.joints[0].mimic.has_value());
  EXPECT_EQ(d.joints[1].origin.xyz, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(d.joints[1].axis, Eigen::Vector3d(0, 0, -1));
  EXPECT_FALSE(d.joints[1].limits.lower.has_value());
  EXPECT_EQ(d.joints[1].limits.upper, 0.5);
  // A fixed joint does not use its axis; exporters write "0 0 0" there, which is accepted.
  EXPECT_EQ(d.joints[2].axis, Eigen::Vector3d(1, 0, 0));
  EXPECT_TRUE(d.warnings.empty());
}

TEST(UrdfParser, InertialMimicAndDynamicsAreKept) {
  const UrdfDocument d = parse(R"(<robot name="r">
  <link name="a">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 1.5"/>
      <mass value="2.5"/>
      <inertia ixx="1" ixy="0.1" ixz="0.2" iyy="2" iyz="0.3" izz="3"/>
    </inertial>
  </link>
  <link name="b"/>
  <link name="c"/>
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/>
    <dynamics damping="0.7" friction="0.2"/></joint>
  <joint name="j2" type="revolute"><parent link="b"/><child link="c"/>
    <limit lower="-1" upper="1" effort="10" velocity="3"/>
    <mimic joint="j1" multiplier="-2" offset="0.5"/></joint>
</robot>)");
  const UrdfInertial& inertial = *d.links[0].inertial;
  EXPECT_EQ(inertial.mass, 2.5);
  EXPECT_EQ(inertial.origin.rpy, Eigen::Vector3d(0, 0, 1.5));
  Eigen::Matrix3d expected;
  expected << 1, 0.1, 0.2, 0.1, 2, 0.3, 0.2, 0.3, 3;
  EXPECT_EQ(inertial.inertia_about_com(), expected);
  EXPECT_EQ(inertial.line, 3);
  EXPECT_EQ(d.joints[0].dynamics.damping, 0.7);
  EXPECT_EQ(d.joints[0].dynamics.friction, 0.2);
  ASSERT_TRUE(d.joints[1].mimic.has_value());
  EXPECT_EQ(d.joints[1].mimic->joint, "j1");
  EXPECT_EQ(d.joints[1].mimic->multiplier, -2.0);
  EXPECT_EQ(d.joints[1].mimic->offset, 0.5);
  EXPECT_EQ(d.joints[1].limits.lower, -1.0);
  EXPECT_EQ(d.joints[1].limits.effort, 10.0);
}

TEST(UrdfParser, MaterialsResolveByNameWhereverDefined) {
  const UrdfDocument d = parse(R"(<robot name="r">
  <link name="a">
    <visual><geometry><sphere radius="1"/></geometry><material name="later"/></visual>
    <visual><geometry><sphere radius="1"/></geometry><material name="inline"><color rgba="0.1 0.2 0.3 0.4"/></material></visual>
    <visual><geometry><sphere radius="1"/></geometry><material name="inline"/></visual>
    <visual><geometry><sphere radius="1"/></geometry><material name="nowhere"/></visual>
    <visual><geometry><sphere radius="1"/></geometry><material name="tex"><texture filename="wood.png"/></material></visual>
  </link>
  <material name="later"><color rgba="1 0.5 0 1"/></material>
  <material name="later"><color rgba="0 0 0 1"/></material>
</robot>)");
  const auto& visuals = d.links[0].visuals;
  ASSERT_EQ(visuals.size(), 5u);
  EXPECT_EQ(visuals[0].rgba, Eigen::Vector4d(1, 0.5, 0, 1));  // robot-level, defined after use
  EXPECT_EQ(visuals[1].rgba, Eigen::Vector4d(0.1, 0.2, 0.3, 0.4));
  EXPECT_EQ(visuals[2].rgba, Eigen::Vector4d(0.1, 0.2, 0.3, 0.4));  // inline definition reused
  EXPECT_FALSE(visuals[3].rgba.has_value());
  EXPECT_EQ(visuals[4].texture_filename, "wood.png");
  ASSERT_EQ(d.materials.size(), 1u);
  EXPECT_EQ(d.materials[0].line, 9);
  ASSERT_EQ(d.warnings.size(), 2u);
  EXPECT_EQ(d.warnings[0], "t.urdf:10: <material name=\"later\">: material \"later\" defined again (first on line 9); the "
                           "first definition is used");
  EXPECT_EQ(d.warnings[1], "t.urdf:6: <material name=\"nowhere\">: material \"nowhere\" has no <color> or <texture> and "
                           "is not defined elsewhere; the visual has no colour");
  // A bad colour is ignored, as urdfdom ignores it.
  EXPECT_EQ(parse(R"(<robot name="r"><material name="m"><color rgba="1 1 2 1"/></material><link name="a"/></robot>)")
                .warnings,
            std::vector<std::string>{"t.urdf:1: <color> in <material name=\"m\">: attribute rgba has component 2.000000; "
                                     "expected 4 numbers in [0, 1] (the colour is ignored, as urdfdom does)"});
}

TEST(UrdfParser, UnsupportedElementsAreWarningsCountedPerName) {
  const UrdfDocument d = parse(R"(<robot name="r">
  <link name="a"><self_collision_checking/></link>
  <link name="b"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/>
    <calibration rising="0"/><safety_controller k_velocity="1"/></joint>
  <gazebo reference="a"/>
  <gazebo reference="b"/>
  <transmission name="t"><joint name="j"/></transmission>
</robot>)");
  const std::vector<std::string> expected{
      "t.urdf:2: <self_collision_checking> in <link name=\"a\">: element not used by robodyn, ignored",
      "t.urdf:5: <calibration> in <joint name=\"j\">: element not used by robodyn, ignored",
      "t.urdf:5: <safety_controller> in <joint name=\"j\">: element not used by robodyn, ignored",
      "t.urdf:6: <gazebo> in <robot name=\"r\">: element not used by robodyn, ignored (2 occurrences, the first here)",
      "t.urdf:8: <transmission name=\"t\">: element not used by robodyn, ignored",
  };
  EXPECT_EQ(d.warnings, expected);
}

TEST(UrdfParser, TopologicalOrderIsDepthFirstInJointOrder) {
  // Tree: base → {left → left_hand, right}; joints listed child-first and out of order.
  const UrdfDocument d = parse(R"(<robot name="r">
  <link name="left_hand"/>
  <link name="right"/>
  <link name="left"/>
  <link name="base"/>
  <joint name="hand" type="fixed"><parent link="left"/><child link="left_hand"/></joint>
  <joint name="to_left" type="fixed"><parent link="base"/><child link="left"/></joint>
  <joint name="to_right" type="fixed"><parent link="base"/><child link="right"/></joint>
</robot>)");
  EXPECT_EQ(d.root_link, 3u);
  EXPECT_EQ(d.root_link_name, "base");
  const std::vector<std::size_t> order{3, 2, 0, 1};  // base, left, left_hand, right
  EXPECT_EQ(d.topological_order, order);
  EXPECT_EQ(d.parent_joint[0], std::optional<std::size_t>(0));
  EXPECT_EQ(d.parent_joint[1], std::optional<std::size_t>(2));
  EXPECT_EQ(d.parent_joint[2], std::optional<std::size_t>(1));
  EXPECT_EQ(d.parent_joint[3], std::nullopt);
  EXPECT_EQ(d.joints[0].parent_link, 2u);
  EXPECT_EQ(d.joints[0].child_link, 0u);
}

TEST(UrdfParser, FurtherChecks) {
  const std::string two_links = R"(<robot name="r">
  <link name="a"/>
  <link name="b"/>
)";
  EXPECT_EQ(error_of(two_links + R"(  <joint name="j" type="fixed"><parent link="a"/><child link="b"/>
    <origin xyz="0 0 0"/><origin xyz="1 0 0"/></joint>
</robot>)"),
            "t.urdf:5: <origin> in <joint name=\"j\">: second <origin> (the first is on line 5); expected at most one");
  EXPECT_EQ(error_of(two_links + R"(  <loop_joint name="l" type="revolute"><link1 link="a"/><link2 link="c"/></loop_joint>
</robot>)"),
            "t.urdf:4: <loop_joint name=\"l\">: unknown link2 link \"c\"; expected the name of a <link> (closest: \"a\", "
            "\"b\")");
  EXPECT_EQ(error_of(two_links + R"(  <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint>
  <loop_joint name="j" type="revolute"><link1 link="a"/><link2 link="b"/></loop_joint>
</robot>)"),
            "t.urdf:5: <loop_joint name=\"j\">: duplicate joint name \"j\" (first on line 4); expected unique joint names");
  // (What urdfdom accepts but robodyn used to refuse is in urdf_leniency_test.cc.)
  // A mimic of an unknown joint is kept, with a warning.
  const UrdfDocument d = parse(two_links + R"(  <joint name="j" type="revolute"><parent link="a"/><child link="b"/>
    <mimic joint="ghost"/></joint>
</robot>)");
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_EQ(d.warnings[0], "t.urdf:4: <joint name=\"j\">: mimics unknown joint \"ghost\"; the mimic is kept but names no joint");
}

TEST(UrdfParser, MessagesStayOneLineForHostileText) {
  // Control characters and very long names are escaped and cut short in messages.
  const std::string long_name(500, 'x');
  const std::string message = error_of("<robot name=\"r\"><link name=\"a&#10;b\"/><link name=\"a&#10;b\"/><link name=\"" +
                                       long_name + "\"/></robot>");
  EXPECT_EQ(message, "t.urdf:1: <link name=\"a\\x0ab\">: duplicate link name \"a\\x0ab\" (first on line 1); expected "
                     "unique link names");
  const std::string long_message = error_of("<robot name=\"r\"><link name=\"" + long_name + "\"/><link name=\"" +
                                            long_name + "\"/></robot>");
  EXPECT_LT(long_message.size(), 400u);
  EXPECT_NE(long_message.find(std::string(80, 'x') + "\"…"), std::string::npos);
}

}  // namespace
}  // namespace robodyn
