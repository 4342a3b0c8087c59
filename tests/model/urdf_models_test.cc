// Every URDF shipped in models/ loads, with counts and values checked against the files.
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "robodyn/model/urdf_parser.h"
#include "models_dir.h"

namespace robodyn {
namespace {

const std::string kModels = ROBODYN_MODELS_DIR;

int count_joints(const UrdfDocument& document, UrdfJointType type) {
  int count = 0;
  for (const UrdfJoint& joint : document.joints) count += joint.type == type ? 1 : 0;
  return count;
}

// Parents come before children in topological_order, and parent_joint agrees with the joints.
void expect_consistent_tree(const UrdfDocument& document) {
  const std::size_t n = document.links.size();
  ASSERT_EQ(document.topological_order.size(), n);
  ASSERT_EQ(document.parent_joint.size(), n);
  std::vector<int> position(n, -1);
  for (std::size_t k = 0; k < n; ++k) position[document.topological_order[k]] = static_cast<int>(k);
  EXPECT_EQ(document.topological_order.front(), document.root_link);
  EXPECT_EQ(document.links[document.root_link].name, document.root_link_name);
  EXPECT_FALSE(document.parent_joint[document.root_link].has_value());
  for (std::size_t link = 0; link < n; ++link) {
    ASSERT_GE(position[link], 0) << "link missing from topological_order: " << document.links[link].name;
    if (link == document.root_link) continue;
    ASSERT_TRUE(document.parent_joint[link].has_value()) << document.links[link].name;
    const UrdfJoint& joint = document.joints[*document.parent_joint[link]];
    EXPECT_EQ(joint.child_link, link);
    EXPECT_EQ(document.links[joint.child_link].name, joint.child);
    EXPECT_EQ(document.links[joint.parent_link].name, joint.parent);
    EXPECT_LT(position[joint.parent_link], position[link]) << joint.name;
  }
}

TEST(UrdfModels, AtlasCountsValuesAndMeshes) {
  const UrdfDocument atlas = parse_urdf_file(kModels + "/atlas/atlas.urdf");
  EXPECT_EQ(atlas.robot_name, "atlas");
  EXPECT_EQ(atlas.links.size(), 70u);
  EXPECT_EQ(atlas.joints.size(), 69u);
  EXPECT_EQ(count_joints(atlas, UrdfJointType::revolute), 30);
  EXPECT_EQ(count_joints(atlas, UrdfJointType::fixed), 39);
  EXPECT_TRUE(atlas.loop_joints.empty());
  EXPECT_EQ(atlas.root_link_name, "pelvis");
  expect_consistent_tree(atlas);

  // <link name="pelvis"> (atlas.urdf line 312): mass 9.509, CoM (0.0111 0 0.0271), inertia.
  const UrdfLink& pelvis = atlas.links[*atlas.find_link("pelvis")];
  EXPECT_EQ(pelvis.line, 312);
  ASSERT_TRUE(pelvis.inertial.has_value());
  EXPECT_EQ(pelvis.inertial->mass, 9.509);
  EXPECT_EQ(pelvis.inertial->origin.xyz, Eigen::Vector3d(0.0111, 0, 0.0271));
  EXPECT_EQ(pelvis.inertial->ixx, 0.1244);
  EXPECT_EQ(pelvis.inertial->ixz, -0.0007);
  EXPECT_EQ(pelvis.inertial->izz, 0.1167);

  // <joint name="l_leg_kny"> (line 762): l_uleg → l_lleg, axis y, damping 0.1, limits.
  const UrdfJoint& knee = atlas.joints[*atlas.find_joint("l_leg_kny")];
  EXPECT_EQ(knee.line, 762);
  EXPECT_EQ(knee.type, UrdfJointType::revolute);
  EXPECT_EQ(knee.parent, "l_uleg");
  EXPECT_EQ(knee.child, "l_lleg");
  EXPECT_EQ(knee.origin.xyz, Eigen::Vector3d(-0.05, 0, -0.374));
  EXPECT_EQ(knee.axis, Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(knee.dynamics.damping, 0.1);
  EXPECT_EQ(knee.limits.lower, 0.0);
  EXPECT_EQ(knee.limits.upper, 2.35637);
  EXPECT_EQ(knee.limits.effort, 890.0);
  EXPECT_EQ(knee.limits.velocity, 12.0);

  // Every mesh is package://Atlas/… and resolves, through the URDF's own folder (models/atlas,
  // matched case-insensitively), to models/atlas/urdf/meshes/….
  const std::filesystem::path meshes = std::filesystem::absolute(kModels + "/atlas/urdf/meshes").lexically_normal();
  int mesh_count = 0;
  auto check_mesh = [&](const UrdfGeometry& geometry) {
    const auto* mesh = std::get_if<UrdfMesh>(&geometry);
    if (mesh == nullptr) return;
    ++mesh_count;
    EXPECT_TRUE(mesh->filename.starts_with("package://Atlas/urdf/meshes/")) << mesh->filename;
    ASSERT_FALSE(mesh->resolved_path.empty()) << mesh->filename;
    EXPECT_TRUE(std::filesystem::is_regular_file(mesh->resolved_path)) << mesh->resolved_path;
    EXPECT_EQ(std::filesystem::path(mesh->resolved_path).parent_path(), meshes);
    EXPECT_EQ(std::filesystem::path(mesh->resolved_path).filename(), std::filesystem::path(mesh->filename).filename());
  };
  for (const UrdfLink& link : atlas.links) {
    for (const UrdfVisual& visual : link.visuals) check_mesh(visual.geometry);
    for (const UrdfCollision& collision : link.collisions) check_mesh(collision.geometry);
  }
  EXPECT_EQ(mesh_count, 60);  // grep -c "<mesh" atlas.urdf

  // l_foot's contact spheres keep their collision group.
  const UrdfLink& foot = atlas.links[*atlas.find_link("l_foot")];
  ASSERT_GE(foot.collisions.size(), 2u);
  EXPECT_EQ(foot.collisions[1].group, "heel");
  EXPECT_EQ(std::get<UrdfSphere>(foot.collisions[1].geometry).radius, 0.0);
  EXPECT_EQ(foot.collisions[1].origin.xyz, Eigen::Vector3d(-0.0876, 0.066, -0.07645));

  // Gazebo and transmission blocks are reported, not silently dropped, and no mesh is missing.
  std::set<std::string> reported;
  for (const std::string& warning : atlas.warnings) {
    EXPECT_EQ(warning.find("not found"), std::string::npos) << warning;
    for (const char* tag : {"<gazebo", "<transmission", "<safety_controller", "<collision_filter_group", "<frame"}) {
      if (warning.find(tag) != std::string::npos) reported.insert(tag);
    }
  }
  EXPECT_EQ(reported.size(), 5u);
}

TEST(UrdfModels, AcrobotValuesAndMaterials) {
  const UrdfDocument acrobot = parse_urdf_file(kModels + "/rbd_test_urdf/Acrobot.urdf");
  EXPECT_EQ(acrobot.robot_name, "DoublePendulum");
  ASSERT_EQ(acrobot.links.size(), 3u);
  ASSERT_EQ(acrobot.joints.size(), 2u);
  EXPECT_EQ(acrobot.root_link_name, "base_link");
  expect_consistent_tree(acrobot);
  EXPECT_TRUE(acrobot.warnings.empty()) << acrobot.warnings.front();
  const UrdfJoint& shoulder = acrobot.joints[0];
  EXPECT_EQ(shoulder.name, "shoulder");
  EXPECT_EQ(shoulder.type, UrdfJointType::continuous);
  EXPECT_EQ(shoulder.origin.xyz, Eigen::Vector3d(0, .15, 0));
  EXPECT_EQ(shoulder.origin.rpy, Eigen::Vector3d::Zero());
  EXPECT_EQ(shoulder.axis, Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(shoulder.dynamics.damping, 0.1);
  EXPECT_EQ(shoulder.dynamics.friction, 0.0);
  EXPECT_FALSE(shoulder.limits.lower.has_value());
  const UrdfLink& lower = acrobot.links[2];
  EXPECT_EQ(lower.inertial->iyy, 0.33);
  EXPECT_EQ(lower.inertial->origin.xyz, Eigen::Vector3d(0, 0, -1));
  ASSERT_EQ(lower.visuals.size(), 1u);
  const auto& cylinder = std::get<UrdfCylinder>(lower.visuals[0].geometry);
  EXPECT_EQ(cylinder.length, 2.1);
  EXPECT_EQ(cylinder.radius, .05);
  EXPECT_EQ(lower.visuals[0].material_name, "blue");
  EXPECT_EQ(lower.visuals[0].rgba, Eigen::Vector4d(0, 0, 1, 1));
  EXPECT_EQ(std::get<UrdfBox>(acrobot.links[0].visuals[0].geometry).size, Eigen::Vector3d(.2, .2, .2));

  const UrdfDocument limited = parse_urdf_file(kModels + "/rbd_test_urdf/Acrobot_with_limits.urdf");
  const UrdfJoint& elbow = limited.joints[1];
  EXPECT_EQ(elbow.limits.lower, -6.28);
  EXPECT_EQ(elbow.limits.upper, 6.28);
  EXPECT_EQ(elbow.limits.velocity, 10.0);
  EXPECT_EQ(elbow.limits.effort, 5.0);
}

TEST(UrdfModels, PlanarSliderAxes) {
  const UrdfDocument slider = parse_urdf_file(kModels + "/rbd_test_urdf/planar_slider.urdf");
  ASSERT_EQ(slider.joints.size(), 3u);
  EXPECT_EQ(count_joints(slider, UrdfJointType::planar), 3);
  EXPECT_EQ(slider.joints[0].axis, Eigen::Vector3d::UnitX());
  EXPECT_EQ(slider.joints[1].axis, Eigen::Vector3d::UnitY());
  EXPECT_EQ(slider.joints[2].axis, Eigen::Vector3d::UnitZ());
  for (const UrdfLink& link : slider.links) EXPECT_FALSE(link.inertial.has_value());
  expect_consistent_tree(slider);
}

TEST(UrdfModels, StrandbeestTreeAndLoopJoints) {
  const UrdfDocument beest = parse_urdf_file(kModels + "/strandbeest/Strandbeest.urdf");
  EXPECT_EQ(beest.links.size(), 92u);
  EXPECT_EQ(beest.joints.size(), 91u);
  EXPECT_EQ(count_joints(beest, UrdfJointType::continuous), 13);
  EXPECT_EQ(count_joints(beest, UrdfJointType::revolute), 60);
  EXPECT_EQ(count_joints(beest, UrdfJointType::fixed), 18);
  ASSERT_EQ(beest.loop_joints.size(), 42u);
  EXPECT_EQ(beest.root_link_name, "crossbar");
  expect_consistent_tree(beest);

  // Strandbeest.urdf line 211.
  const UrdfLoopJoint& loop = beest.loop_joints[0];
  EXPECT_EQ(loop.name, "pair01_leg1_loop_f_g");
  EXPECT_EQ(loop.line, 211);
  EXPECT_EQ(loop.type, UrdfJointType::continuous);
  EXPECT_EQ(loop.axis, Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(loop.link1, "pair01_leg1_bar_f");
  EXPECT_EQ(beest.links[loop.link1_index].name, loop.link1);
  EXPECT_EQ(loop.link1_pose.xyz, Eigen::Vector3d(0, 0, 0.394));
  EXPECT_EQ(loop.link2, "pair01_leg1_bars_g_h_i");
  EXPECT_EQ(beest.links[loop.link2_index].name, loop.link2);
  EXPECT_EQ(loop.link2_pose.xyz, Eigen::Vector3d(0.3624, 0, -0.0582));
  for (const UrdfLoopJoint& l : beest.loop_joints) EXPECT_NE(l.link1_index, l.link2_index);

  // Robot-level materials, and a name-only reference resolved through them.
  EXPECT_EQ(beest.materials.size(), 6u);
  EXPECT_EQ(beest.materials[0].name, "#FF9619");
  const UrdfLink& bar = beest.links[*beest.find_link("pair01_bar_l")];
  EXPECT_EQ(bar.visuals[0].material_name, "#2F4858");
  EXPECT_EQ(bar.visuals[0].rgba, Eigen::Vector4d(0.18431373, 0.28235295, 0.34509805, 1));
  // "orange" is defined inline in crossbar's visual and reused by name in crank_axle's.
  const UrdfLink& crank = beest.links[*beest.find_link("crank_axle")];
  EXPECT_EQ(crank.visuals[0].material_name, "orange");
  EXPECT_EQ(crank.visuals[0].rgba, Eigen::Vector4d(1, .6392, .0980, 1));
}

}  // namespace
}  // namespace robodyn
