// One test per class of bad URDF input: the error's one-line message and its line number.
// Sources are parsed from strings named "bad.urdf"; line 1 is the line of R"(.
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "robodyn/model/urdf_parser.h"
#include "models_dir.h"

namespace robodyn {
namespace {

struct Failure {
  std::string message;
  int line = 0;
};

// The UrdfError that parsing `xml` throws; fails the test if it parses.
Failure parse_failure(std::string_view xml) {
  UrdfParseOptions options;
  options.use_package_path_environment = false;
  try {
    parse_urdf_string(xml, "bad.urdf", options);
  } catch (const UrdfError& error) {
    EXPECT_EQ(error.file(), "bad.urdf");
    EXPECT_EQ(std::string(error.what()).find('\n'), std::string::npos) << "message must be one line";
    return {error.what(), error.line()};
  }
  ADD_FAILURE() << "expected a UrdfError for:\n" << xml;
  return {};
}

void expect_failure(std::string_view xml, int line, const std::string& message) {
  const Failure failure = parse_failure(xml);
  EXPECT_EQ(failure.line, line);
  EXPECT_EQ(failure.message, message);
}

TEST(UrdfErrors, MalformedXmlReportsTinyxmlLine) {
  expect_failure(R"(<robot name="r">
  <link name="a">
</robot>)",
                 2, "bad.urdf:2: malformed XML: XML_ERROR_MISMATCHED_ELEMENT: XMLElement name=link; expected well-formed XML");
  expect_failure("<robot name=\"r\"><link name=\"a\" x=\"1\" x=\"2\"/></robot>", 1,
                 "bad.urdf:1: malformed XML: XML_ERROR_PARSING_ATTRIBUTE: XMLElement name=link; expected well-formed XML");
  expect_failure("", 0, "bad.urdf: malformed XML: XML_ERROR_EMPTY_DOCUMENT; expected well-formed XML");
  expect_failure(std::string_view("<robot name=\"r\">\n<link name=\"a\"/>\0</robot>", 38), 2,
                 "bad.urdf:2: malformed XML: a NUL byte at offset 33; expected text");
}

TEST(UrdfErrors, MissingRootRobot) {
  expect_failure(R"(<?xml version="1.0"?>
<sdf version="1.6"/>)",
                 2, "bad.urdf:2: <sdf>: root element is <sdf>; expected <robot>");
  expect_failure(R"(<robot name="r"><link name="a"/></robot>
<robot name="s"/>)",
                 2, "bad.urdf:2: <robot name=\"s\">: a second top-level element after <robot>; expected only one <robot>");
  expect_failure(R"(<robot>
  <link name="a"/>
</robot>)",
                 1, "bad.urdf:1: <robot>: missing attribute name; expected <robot name=\"…\">");
  expect_failure(R"(<robot name="empty">
</robot>)",
                 1, "bad.urdf:1: <robot name=\"empty\">: no <link>; expected at least one link");
}

TEST(UrdfErrors, MissingLinkOrJointName) {
  expect_failure(R"(<robot name="r">
  <link/>
</robot>)",
                 2, "bad.urdf:2: <link> in <robot name=\"r\">: missing attribute name; expected <link name=\"…\">");
  expect_failure(R"(<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="" type="fixed"><parent link="a"/><child link="b"/></joint>
</robot>)",
                 4, "bad.urdf:4: <joint> in <robot name=\"r\">: empty attribute name; expected a non-empty name");
}

TEST(UrdfErrors, DuplicateLinkName) {
  expect_failure(R"(<robot name="r">
  <link name="arm"/>
  <link name="hand"/>
  <link name="arm"/>
</robot>)",
                 4, "bad.urdf:4: <link name=\"arm\">: duplicate link name \"arm\" (first on line 2); expected unique link names");
}

TEST(UrdfErrors, DuplicateJointName) {
  expect_failure(R"(<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint>
  <joint name="j" type="fixed"><parent link="b"/><child link="c"/></joint>
</robot>)",
                 6, "bad.urdf:6: <joint name=\"j\">: duplicate joint name \"j\" (first on line 5); expected unique joint names");
}

TEST(UrdfErrors, UnknownParentOrChildLink) {
  const char* kLinks = R"(<robot name="r">
  <link name="upper_link"/>
  <link name="lower_link"/>
)";
  expect_failure(std::string(kLinks) + R"(  <joint name="elbow" type="revolute">
    <parent link="upper_link"/>
    <child link="lowr_link"/>
  </joint>
</robot>)",
                 4, "bad.urdf:4: <joint name=\"elbow\">: unknown child link \"lowr_link\"; expected the name of a <link> "
                    "(closest: \"lower_link\", \"upper_link\")");
  expect_failure(std::string(kLinks) + R"(  <joint name="elbow" type="revolute">
    <parent link="base"/>
    <child link="lower_link"/>
  </joint>
</robot>)",
                 4, "bad.urdf:4: <joint name=\"elbow\">: unknown parent link \"base\"; expected the name of a <link> "
                    "(closest: \"upper_link\", \"lower_link\")");  // a tie: document order
  expect_failure(std::string(kLinks) + R"(  <joint name="elbow" type="revolute">
    <parent link="upper_link"/>
  </joint>
</robot>)",
                 4, "bad.urdf:4: <joint name=\"elbow\">: missing <child>; expected one <child> inside <joint>");
}

TEST(UrdfErrors, LinkWithTwoParents) {
  expect_failure(R"(<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <joint name="a_to_c" type="fixed"><parent link="a"/><child link="c"/></joint>
  <joint name="b_to_c" type="fixed"><parent link="b"/><child link="c"/></joint>
</robot>)",
                 6, "bad.urdf:6: <joint name=\"b_to_c\">: link \"c\" already has parent joint \"a_to_c\" (line 5); "
                    "expected one parent joint per link (write loop closures as <loop_joint>)");
}

TEST(UrdfErrors, Cycle) {
  expect_failure(R"(<robot name="r">
  <link name="root"/>
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <joint name="root_to_a" type="fixed"><parent link="root"/><child link="a"/></joint>
  <joint name="b_to_c" type="fixed"><parent link="b"/><child link="c"/></joint>
  <joint name="c_to_b" type="fixed"><parent link="c"/><child link="b"/></joint>
</robot>)",
                 8, "bad.urdf:8: <joint name=\"c_to_b\">: closes a kinematic cycle through links \"c\" → \"b\" → \"c\"; "
                    "expected a tree (write loop closures as <loop_joint>)");
  expect_failure(R"(<robot name="r">
  <link name="a"/>
  <joint name="a_to_a" type="fixed"><parent link="a"/><child link="a"/></joint>
</robot>)",
                 3, "bad.urdf:3: <joint name=\"a_to_a\">: link \"a\" is both parent and child; expected two different links");
}

TEST(UrdfErrors, TwoRootsNamesBoth) {
  expect_failure(R"(<robot name="r">
  <link name="torso"/>
  <link name="arm"/>
  <link name="tool"/>
  <joint name="torso_to_arm" type="revolute"><parent link="torso"/><child link="arm"/></joint>
</robot>)",
                 4, "bad.urdf:4: <link name=\"tool\">: 2 root links (links without a parent joint): \"torso\", \"tool\"; "
                    "expected exactly one root (connect the others by joints)");
}

TEST(UrdfErrors, UnknownJointType) {
  expect_failure(R"(<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="hinge"><parent link="a"/><child link="b"/></joint>
</robot>)",
                 4, "bad.urdf:4: <joint name=\"j\">: unknown joint type \"hinge\"; expected one of revolute, continuous, "
                    "prismatic, fixed, floating, planar");
  expect_failure(R"(<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <loop_joint name="l" type="floating"><link1 link="a"/><link2 link="b"/></loop_joint>
</robot>)",
                 4, "bad.urdf:4: <loop_joint name=\"l\">: unknown loop joint type \"floating\"; expected one of revolute, "
                    "continuous, prismatic, fixed");
}

// A two-link robot whose joint origin has the given xyz attribute (line 5).
std::string with_origin_xyz(const std::string& xyz) {
  return R"(<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="fixed"><parent link="a"/><child link="b"/>
    <origin xyz=")" + xyz + R"("/>
  </joint>
</robot>)";
}

TEST(UrdfErrors, MalformedNumbers) {
  const std::string where = "bad.urdf:5: <origin> in <joint name=\"j\">: attribute xyz=";
  expect_failure(with_origin_xyz("1.0.2 0 0"), 5, where + "\"1.0.2 0 0\": \"1.0.2\" is not a number; expected 3 finite numbers");
  expect_failure(with_origin_xyz("1 0"), 5, where + "\"1 0\" has 2 values; expected 3 finite numbers");
  expect_failure(with_origin_xyz("1 0 0 0"), 5, where + "\"1 0 0 0\" has 4 values; expected 3 finite numbers");
  expect_failure(with_origin_xyz("0 nan 0"), 5, where + "\"0 nan 0\": \"nan\" is not finite; expected 3 finite numbers");
  expect_failure(with_origin_xyz("0 0 -inf"), 5, where + "\"0 0 -inf\": \"-inf\" is not finite; expected 3 finite numbers");
  expect_failure(with_origin_xyz("1e999 0 0"), 5, where + "\"1e999 0 0\": \"1e999\" is out of range; expected 3 finite numbers");
  expect_failure(with_origin_xyz("0x1 0 0"), 5, where + "\"0x1 0 0\": \"0x1\" is not a number; expected 3 finite numbers");
  expect_failure(with_origin_xyz("1,0,0"), 5, where + "\"1,0,0\" has 1 value; expected 3 finite numbers");
  expect_failure(with_origin_xyz("+-1 0 0"), 5, where + "\"+-1 0 0\": \"+-1\" is not a number; expected 3 finite numbers");
  // Accepted spellings: leading '+', '.5', exponents, extra whitespace.
  const UrdfDocument ok = parse_urdf_string(with_origin_xyz(" +1  .5\t-2e-1 "), "ok.urdf");
  EXPECT_EQ(ok.joints[0].origin.xyz, Eigen::Vector3d(1, 0.5, -0.2));
}

// Negative masses, zero axes and unknown or bad geometry are warnings, as urdfdom reads them:
// urdf_leniency_test.cc.

TEST(UrdfErrors, UnreadableFile) {
  const std::string missing = "no/such/dir/robot.urdf";
  try {
    parse_urdf_file(missing);
    ADD_FAILURE() << "expected a UrdfError";
  } catch (const UrdfError& error) {
    EXPECT_EQ(std::string(error.what()), missing + ": cannot read: No such file or directory; expected a readable URDF file");
    EXPECT_EQ(error.line(), 0);
  }
  const std::string directory = ROBODYN_MODELS_DIR;
  try {
    parse_urdf_file(directory);
    ADD_FAILURE() << "expected a UrdfError";
  } catch (const UrdfError& error) {
    EXPECT_EQ(std::string(error.what()), directory + ": cannot read: is a directory; expected a URDF file");
  }
}

TEST(UrdfErrors, ErrorLinesInFilesMatchTheFile) {
  // The same located message when the bad URDF comes from a file.
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("robodyn_urdf_errors_test_" + std::to_string(::getpid()) + ".urdf");
  {
    std::ofstream out(path);
    out << "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"a\"/>\n</robot>\n";
  }
  try {
    parse_urdf_file(path.string());
    ADD_FAILURE() << "expected a UrdfError";
  } catch (const UrdfError& error) {
    EXPECT_EQ(error.line(), 4);
    EXPECT_EQ(std::string(error.what()), path.string() + ":4: <link name=\"a\">: duplicate link name \"a\" (first on line 3); "
                                                          "expected unique link names");
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace robodyn
