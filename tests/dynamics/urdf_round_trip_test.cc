// read → write → read gives the same mechanism and the same dynamics (1e-12 relative: the
// only loss is the rotation → rpy → rotation round trip, ~1e-16, amplified by O(100)-entry
// sums), on Atlas, the Acrobot (a fixed base: the world is written as a link), the
// Strandbeest (loop joints) and random trees.
#include <gtest/gtest.h>

#include "dynamics_test_util.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/model/urdf_writer.h"
#include "models_dir.h"

namespace robodyn {
namespace {

const std::string kModels = ROBODYN_MODELS_DIR;

void expect_same_dynamics(const Mechanism& a, const Mechanism& b) {
  ASSERT_EQ(a.nq(), b.nq());
  ASSERT_EQ(a.nv(), b.nv());
  ASSERT_EQ(a.num_bodies(), b.num_bodies());
  EXPECT_EQ(a.q_names(), b.q_names());
  EXPECT_EQ(a.frames().size(), b.frames().size());
  EXPECT_EQ(a.visuals().size(), b.visuals().size());
  EXPECT_EQ(a.collisions().size(), b.collisions().size());
  EXPECT_EQ(a.loop_joints().size(), b.loop_joints().size());
  for (int j = 0; j < a.num_joints(); ++j) {
    EXPECT_EQ(a.joint(j).name, b.joint(j).name);
    EXPECT_EQ(a.joint(j).limits.effort, b.joint(j).limits.effort);
  }
  MechanismState<double> sa(a), sb(b);
  DynamicsResult<double> ra(a), rb(b);
  std::mt19937 rng(12);
  set_random_state(sa, rng);
  sb.set_q(sa.q());
  sb.set_v(sa.v());
  mass_matrix_and_bias(sa, ra);
  mass_matrix_and_bias(sb, rb);
  EXPECT_LT((ra.mass_matrix - rb.mass_matrix).norm(), 1e-12 * ra.mass_matrix.norm());
  EXPECT_LT((ra.bias - rb.bias).norm(), 1e-12 * (1 + ra.bias.norm()));
}

Mechanism round_trip(const Mechanism& m, bool floating) {
  const std::string text = mechanism_to_urdf(m);
  return mechanism_from_urdf_document(parse_urdf_string(text, "round_trip.urdf"), {.floating = floating});
}

TEST(UrdfRoundTrip, Atlas) {
  const Mechanism atlas = mechanism_from_urdf(kModels + "/atlas/atlas.urdf", {.floating = true});
  expect_same_dynamics(atlas, round_trip(atlas, true));
}

TEST(UrdfRoundTrip, AcrobotFixedBaseWritesTheWorldAsALink) {
  const Mechanism acrobot = mechanism_from_urdf(kModels + "/rbd_test_urdf/Acrobot.urdf");
  const std::string text = mechanism_to_urdf(acrobot);
  EXPECT_NE(text.find("<link name=\"world\">"), std::string::npos);
  expect_same_dynamics(acrobot, round_trip(acrobot, false));
}

TEST(UrdfRoundTrip, StrandbeestKeepsItsLoopJoints) {
  const Mechanism beest = mechanism_from_urdf(kModels + "/strandbeest/Strandbeest.urdf");
  EXPECT_EQ(beest.loop_joints().size(), 42u);
  expect_same_dynamics(beest, round_trip(beest, false));
}

TEST(UrdfRoundTrip, RandomTreesOfEveryUrdfJointType) {
  using J = JointType;
  for (int seed = 1; seed <= 3; ++seed) {
    const Mechanism m = random_tree_mechanism({J::revolute, J::prismatic, J::planar, J::revolute, J::floating, J::fixed, J::revolute}, seed, true);
    expect_same_dynamics(m, round_trip(m, false));  // the floating root is in the file
  }
  const Mechanism sph = random_tree_mechanism({J::spherical}, 1);
  EXPECT_THROW(mechanism_to_urdf(sph), Error);
}

}  // namespace
}  // namespace robodyn
