// The builder's validation: every structural error is reported with the names involved,
// and fixed-joint merging keeps mass, frames and geometry.
#include <gtest/gtest.h>

#include "robodyn/model/mechanism_builder.h"

namespace robodyn {
namespace {

SpatialInertia<double> unit_inertia() {
  return SpatialInertia<double>::from_com(1.0, Vec3<double>(0, 0, -0.5), Mat3<double>::Identity() * 0.1);
}

JointSpec joint(const std::string& name, JointType type, BodyId parent, BodyId child) {
  JointSpec s;
  s.name = name;
  s.type = type;
  s.parent = parent;
  s.child = child;
  s.X_PJ.p = Vec3<double>(0, 0, -1);
  return s;
}

std::string error_of(const MechanismBuilder& b) {
  try {
    b.build();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(MechanismBuilder, ReportsStructuralErrorsByName) {
  {
    MechanismBuilder b;
    const BodyId a = b.add_body("a", unit_inertia());
    b.add_body("a", unit_inertia());
    b.add_joint(joint("j", JointType::revolute, 0, a));
    EXPECT_NE(error_of(b).find("duplicate body name 'a'"), std::string::npos);
  }
  {
    MechanismBuilder b;
    const BodyId a = b.add_body("a", unit_inertia());
    const BodyId c = b.add_body("c", unit_inertia());
    b.add_joint(joint("j1", JointType::revolute, 0, a));
    b.add_joint(joint("j2", JointType::revolute, 0, c));
    b.add_joint(joint("j3", JointType::revolute, a, c));
    EXPECT_NE(error_of(b).find("body 'c' has two parent joints: 'j2' and 'j3'"), std::string::npos);
  }
  {
    MechanismBuilder b;
    const BodyId a = b.add_body("a", unit_inertia());
    const BodyId c = b.add_body("c", unit_inertia());
    b.add_joint(joint("j1", JointType::revolute, a, c));
    b.add_joint(joint("j2", JointType::revolute, c, a));
    EXPECT_NE(error_of(b).find("not connected to the world (part of a cycle)"), std::string::npos);
  }
  {
    MechanismBuilder b;
    b.add_body("orphan", unit_inertia());
    EXPECT_NE(error_of(b).find("'orphan' is not connected to the world (no parent joint)"), std::string::npos);
  }
  {
    MechanismBuilder b;
    const BodyId a = b.add_body("a", unit_inertia());
    JointSpec s = joint("j", JointType::revolute, 0, a);
    s.axis = Vec3<double>::Zero();
    b.add_joint(s);
    EXPECT_NE(error_of(b).find("joint 'j': axis must be a finite non-zero vector"), std::string::npos);
  }
  {
    MechanismBuilder b;
    const BodyId a = b.add_body("a", SpatialInertia<double>::from_com(-1.0, Vec3<double>::Zero(), Mat3<double>::Identity()));
    b.add_joint(joint("j", JointType::revolute, 0, a));
    EXPECT_NE(error_of(b).find("body 'a' (moved by joint 'j'): mass -1 is negative"), std::string::npos);
    BuildOptions lenient;
    lenient.strict_inertia = false;
    EXPECT_GE(b.build(lenient).warnings().size(), 1u);
  }
}

TEST(MechanismBuilder, MergingFixedJointsKeepsMassFramesAndGeometry) {
  MechanismBuilder b;
  const BodyId arm = b.add_body("arm", unit_inertia());
  const BodyId tool = b.add_body("tool", unit_inertia());
  b.add_joint(joint("shoulder", JointType::revolute, 0, arm));
  b.add_joint(joint("weld", JointType::fixed, arm, tool));
  Visual v;
  v.body = tool;
  v.geometry = BoxGeometry{};
  b.add_visual(v);
  const Mechanism merged = b.build();
  EXPECT_EQ(merged.num_bodies(), 2);
  EXPECT_DOUBLE_EQ(merged.total_mass(), 2.0);
  const Frame& f = merged.frame(merged.find_frame("tool"));
  EXPECT_EQ(f.body, merged.find_body("arm"));
  EXPECT_DOUBLE_EQ(f.X_BF.p.z(), -1.0);
  ASSERT_EQ(merged.visuals().size(), 1u);
  EXPECT_EQ(merged.visuals()[0].body, merged.find_body("arm"));
  EXPECT_DOUBLE_EQ(merged.visuals()[0].X_BG.p.z(), -1.0);
  // The merged CoM: arm's at z = −0.5, tool's at −1.5 in the arm frame.
  EXPECT_NEAR(merged.body(1).inertia.center_of_mass().z(), -1.0, 1e-15);
  BuildOptions keep;
  keep.merge_fixed_joints = false;
  const Mechanism kept = b.build(keep);
  EXPECT_EQ(kept.num_bodies(), 3);
  EXPECT_EQ(kept.nv(), 1);
}

}  // namespace
}  // namespace robodyn
