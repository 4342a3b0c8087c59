// What urdfdom (Debian's check_urdf, 3.0.1) accepts, robodyn reads: each case below was checked to
// pass check_urdf. Both sides of every relaxed check: the file loads with a located warning, and
// for physics warnings `strict` refuses it with the same message.
#include <string>

#include <gtest/gtest.h>

#include "robodyn/model/urdf_mechanism.h"

namespace robodyn {
namespace {

UrdfDocument parse(const std::string& xml) {
  UrdfParseOptions options;
  options.use_package_path_environment = false;
  return parse_urdf_string(xml, "t.urdf", options);
}

Mechanism load(const std::string& xml, bool strict) {
  UrdfMechanismOptions options;
  options.strict = strict;
  options.parse.use_package_path_environment = false;
  return mechanism_from_urdf_document(parse_urdf_string(xml, "t.urdf", options.parse), options);
}

bool has_warning(const std::vector<std::string>& warnings, const std::string& text) {
  for (const std::string& w : warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

// Lenient: loads with a warning containing `text`. Strict: refused with that text, at `line`.
void expect_physics_warning(const std::string& xml, const std::string& text, int line) {
  const Mechanism m = load(xml, false);
  EXPECT_TRUE(has_warning(m.warnings(), text)) << text << "\nnot among the warnings of\n" << xml;
  try {
    load(xml, true);
    ADD_FAILURE() << "strict loads\n" << xml;
  } catch (const UrdfError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
  }
}

// A format warning: loads, with the warning, strict or not.
void expect_format_warning(const std::string& xml, const std::string& text) {
  for (bool strict : {false, true}) {
    const Mechanism m = load(xml, strict);
    EXPECT_TRUE(has_warning(m.warnings(), text)) << text << "\nnot among the warnings of\n" << xml;
  }
}

// A robot with link "a" (body given by `a`) and a massive link "b" on a revolute joint.
std::string robot(const std::string& a, const std::string& extra = "") {
  return R"(<robot name="r">
  )" + a + R"(
  <link name="b"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)" + extra + R"(
</robot>)";
}

TEST(UrdfLeniency, FormatOddities) {
  expect_format_warning(robot(R"(<link name="a"><visual><geometry><box size="1 1 1"/></geometry>
    <material name="m"><texture/></material></visual></link>)"),
                        "t.urdf:3: <texture> in <material name=\"m\">: <texture> without a filename; ignored");
  expect_format_warning(robot(R"(<link name="a"><visual><geometry><cone radius="1"/></geometry></visual></link>)"),
                        "t.urdf:2: <cone> in <link name=\"a\">: unknown geometry <cone>; expected one of <box>, "
                        "<cylinder>, <sphere>, <mesh>, <capsule> (the <visual> is ignored, as urdfdom does)");
  expect_format_warning(robot(R"(<link name="a"><visual><origin xyz="0 0 1"/></visual></link>)"),
                        "t.urdf:2: <visual> in <link name=\"a\">: missing <geometry>");
  expect_format_warning(robot(R"(<link name="a"><collision><geometry><mesh/></geometry></collision></link>)"),
                        "missing attribute filename; expected <mesh filename=\"…\"> (the <collision> is ignored");
  std::string unnamed = robot(R"(<link name="a"/>)");
  unnamed.replace(unnamed.find("name=\"r\""), 8, "name=\"\"");
  expect_format_warning(unnamed, "t.urdf:1: <robot>: empty robot name");
  expect_format_warning(robot(R"(<link name="a"/>)", R"(
  <gazebo reference="a"/>
  <transmission name="t"/>
  <gazebo reference="b"/>)"),
                        "t.urdf:6: <gazebo> in <robot name=\"r\">: element not used by robodyn, ignored (2 occurrences, the first here)");
  const UrdfDocument d = parse(robot(R"(<link name="a"><visual><geometry><cone radius="1"/></geometry></visual></link>)"));
  EXPECT_TRUE(d.links[0].visuals.empty());
  EXPECT_TRUE(d.physics_warnings.empty());
}

TEST(UrdfLeniency, CapsuleIsGeometry) {
  const std::string xml = robot(R"(<link name="a"><collision><geometry><capsule radius="0.1" length="0.5"/></geometry>
    </collision></link>)");
  const UrdfDocument d = parse(xml);
  ASSERT_EQ(d.links[0].collisions.size(), 1u);
  EXPECT_EQ(std::get<UrdfCapsule>(d.links[0].collisions[0].geometry).length, 0.5);
  EXPECT_TRUE(d.warnings.empty());
  const Mechanism m = load(xml, true);
  ASSERT_EQ(m.collisions().size(), 1u);
  EXPECT_EQ(std::get<CapsuleGeometry>(m.collisions()[0].geometry).radius, 0.1);
}

TEST(UrdfLeniency, InertialDefaultsAndIgnoredInertials) {
  // Missing components are 0; the mass is kept.
  const std::string partial = robot(R"(<link name="a"><inertial><mass value="2"/><inertia ixx="1" iyy="1" izz="1"/>
    </inertial></link>)");
  expect_physics_warning(partial, "t.urdf:2: <inertia> in <link name=\"a\">: missing attributes ixy, ixz, iyz; taken as 0", 2);
  EXPECT_EQ(parse(partial).links[0].inertial->mass, 2.0);
  const std::string no_inertia = robot(R"(<link name="a"><inertial><mass value="2"/></inertial></link>)");
  expect_physics_warning(no_inertia, "<inertial> in <link name=\"a\">: no <inertia>; the rotational inertia", 2);
  EXPECT_EQ(parse(no_inertia).links[0].inertial->ixx, 0.0);
  // What cannot be defaulted drops the <inertial>, as urdfdom does.
  const std::string negative = robot(R"(<link name="a"><inertial><mass value="-0.5"/></inertial></link>)");
  expect_physics_warning(negative, "negative mass \"-0.5\"; expected mass ≥ 0 kg (the <inertial> is ignored", 2);
  EXPECT_FALSE(parse(negative).links[0].inertial.has_value());
  expect_physics_warning(robot(R"(<link name="a"><inertial><mass value=""/></inertial></link>)"),
                         "attribute value=\"\" has 0 values; expected a finite number (the <inertial> is ignored", 2);
}

TEST(UrdfLeniency, JointOddities) {
  const std::string limits = robot(R"(<link name="a"/>)");
  std::string swapped = limits;
  swapped.replace(swapped.find("lower=\"-1\" upper=\"1\""), 20, "lower=\"1\" upper=\"-1\"");
  expect_physics_warning(swapped, "t.urdf:5: <limit> in <joint name=\"j\">: lower \"1\" is above upper \"-1\"; the "
                                  "position limits are ignored", 5);
  EXPECT_FALSE(parse(swapped).joints[0].limits.lower.has_value());
  std::string zero_axis = limits;
  zero_axis.replace(zero_axis.find("0 0 1"), 5, "0 0 0");
  expect_physics_warning(zero_axis, "zero axis \"0 0 0\"; the default axis (1, 0, 0) is used", 4);
  expect_physics_warning(robot(R"(<link name="a"/>)", R"(
  <link name="c"/>
  <joint name="k" type="continuous"><parent link="b"/><child link="c"/><dynamics damping="-1"/></joint>)"),
                         "t.urdf:7: <dynamics> in <joint name=\"k\">: negative damping \"-1\"; 0 is used", 7);
}

// A link "a" with this inertia on a revolute joint from the world.
std::string moving_link(const std::string& inertia) {
  return R"(<robot name="r">
  <link name="world"/>
  <link name="a"><inertial><mass value="1"/><inertia )" + inertia + R"(/></inertial></link>
  <joint name="j" type="revolute"><parent link="world"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";
}

TEST(UrdfLeniency, TriangleInequality) {
  // 0.1 + 0.1 < 0.2001: rounding in the file, flagged as such.
  expect_physics_warning(moving_link(R"(ixx="0.1" iyy="0.1" izz="0.2001" ixy="0" ixz="0" iyz="0")"),
                         "body 'a' (moved by joint 'j'): principal moments about the CoM (0.1, 0.1, 0.2001) violate the "
                         "triangle inequality (the largest exceeds the sum of the others by 0.05 %, rounding in the file?)",
                         3);
  // Within 1e-9 is not even a warning.
  EXPECT_TRUE(load(moving_link(R"(ixx="0.1" iyy="0.1" izz="0.2" ixy="0" ixz="0" iyz="0")"), true).warnings().empty());
}

TEST(UrdfLeniency, MasslessLinkWithMassiveSubtreeIsFine) {
  // A floating cart-pole's slide bar: the prismatic "cart" link has no mass, the pole has.
  const std::string xml = R"(<robot name="cartpole">
  <link name="world"/>
  <link name="slider"/>
  <link name="pole"><inertial><origin xyz="0 0 0.5"/><mass value="1"/>
    <inertia ixx="0.1" iyy="0.1" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="slide" type="prismatic"><parent link="world"/><child link="slider"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="hinge" type="continuous"><parent link="slider"/><child link="pole"/><axis xyz="0 1 0"/></joint>
</robot>)";
  EXPECT_TRUE(load(xml, true).warnings().empty());
}

TEST(UrdfLeniency, MasslessLeafIsASingularJoint) {
  const std::string xml = R"(<robot name="r">
  <link name="world"/>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="finger"/>
  <joint name="shoulder" type="revolute"><parent link="world"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="knuckle" type="continuous"><parent link="arm"/><child link="finger"/><axis xyz="0 1 0"/></joint>
</robot>)";
  expect_physics_warning(xml, "joint 'knuckle' (moving body 'finger') is singular", 4);
}

TEST(UrdfLeniency, MeshNotFoundNamesTheSearchPath) {
  const Mechanism m = load(robot(R"(<link name="a"><visual><geometry><mesh filename="package://nowhere/x.stl"/>
    </geometry></visual></link>)"),
                           true);
  EXPECT_TRUE(has_warning(m.warnings(), "--package-path directories, then ROBODYN_PACKAGE_PATH"));
}

}  // namespace
}  // namespace robodyn
