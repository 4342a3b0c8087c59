// world_aligned_jacobian: the path-only Jacobian of a body point with world axes, checked on
// random trees with every joint type (fixed and floating base) against the full-state
// kinematics it avoids: J v must be the angular velocity of the body and the velocity of the
// point from the velocity pass (V_WB), and its columns those of geometric_jacobian and
// point_jacobian; it does not allocate.
#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "dynamics_test_util.h"
#include "robodyn/dynamics/world_aligned_jacobian.h"
#include "robodyn/model/random_mechanism.h"
#include "robodyn/model/urdf_mechanism.h"
#include "models_dir.h"

namespace robodyn {
namespace {

// [ω_WB; velocity of p_B] from the state's own velocity kinematics (twists about the world
// origin in world coordinates: the point's velocity is v_O + ω × p).
Vec6<double> point_twist(MechanismState<double>& state, BodyId body, const Vec3<double>& p_B) {
  const Motion<double>& V = state.V_WB(body);
  const Vec3<double> p = state.X_WB(body).transform_point(p_B);
  Vec6<double> out;
  out << V.ang, V.lin + V.ang.cross(p);
  return out;
}

void check_mechanism(const Mechanism& mech, std::uint64_t seed) {
  MechanismState<double> state(mech);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Mat6X<double> J_path(6, mech.nv()), J_cached(6, mech.nv()), J_geo(6, mech.nv());
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jp(3, mech.nv());
  for (int trial = 0; trial < 5; ++trial) {
    set_random_state(state, rng);
    for (BodyId b = 0; b < mech.num_bodies(); ++b) {
      const Vec3<double> p_B(u(rng), u(rng), u(rng));
      state.invalidate();
      world_aligned_jacobian(state, b, p_B, J_path);
      state.update_positions();
      world_aligned_jacobian(state, b, p_B, J_cached);
      const Vec6<double> twist = point_twist(state, b, p_B);
      EXPECT_LT((J_path * state.v() - twist).norm(), 1e-12 * (1 + twist.norm())) << "body " << b;
      EXPECT_LT((J_path - J_cached).cwiseAbs().maxCoeff(), 1e-12) << "body " << b;
      geometric_jacobian(state, b, 0, J_geo);
      point_jacobian(state, b, p_B, Jp);
      EXPECT_LT((J_path.topRows<3>() - J_geo.topRows<3>()).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT((J_path.bottomRows<3>() - Jp).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

TEST(WorldAlignedJacobian, RandomTreesEveryJointTypeFixedBase) {
  for (std::uint64_t seed : {1, 2, 3}) check_mechanism(testing::mixed_tree(seed, false), seed);
}

TEST(WorldAlignedJacobian, RandomTreesEveryJointTypeFloatingBase) {
  for (std::uint64_t seed : {4, 5, 6}) check_mechanism(testing::mixed_tree(seed, true), seed);
}

TEST(WorldAlignedJacobian, AtlasFootAndColumnsOffThePathAreZero) {
  const Mechanism atlas = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf", {.floating = true});
  check_mechanism(atlas, 7);
  MechanismState<double> state(atlas);
  std::mt19937 rng(8);
  set_random_state(state, rng);
  const BodyId foot = atlas.find_body("l_foot");
  Mat6X<double> J = Mat6X<double>::Constant(6, atlas.nv(), 7.0);  // stale entries must go
  world_aligned_jacobian(state, foot, Vec3<double>::Zero(), J);
  std::vector<bool> on_path(atlas.nv(), false);
  for (BodyId b = foot; b > 0; b = atlas.parent_body(b))
    for (int k = 0; k < atlas.body_nv()[b]; ++k) on_path[atlas.body_v_index()[b] + k] = true;
  int path_columns = 0;
  for (int k = 0; k < atlas.nv(); ++k) {
    if (on_path[k]) {
      ++path_columns;
      EXPECT_GT(J.col(k).norm(), 1e-3) << atlas.v_names()[k];
    } else {
      EXPECT_EQ(J.col(k).norm(), 0.0) << atlas.v_names()[k];
    }
  }
  EXPECT_EQ(path_columns, 12);  // the floating base and six leg joints
}

// A chain deeper than the function's path segment (64 bodies), so the path is collected in
// several segments; every third joint frame is only translated (the R_PJ = 1 shortcut) and
// the revolute axes alternate between coordinate axes (the ±e_k shortcut) and general ones.
Mechanism deep_chain(int n) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  MechanismBuilder builder("deep_chain");
  BodyId parent = MechanismBuilder::world();
  for (int i = 0; i < n; ++i) {
    const BodyId child = builder.add_body("b" + std::to_string(i), random_inertia(100 + i));
    JointSpec spec;
    spec.name = "j" + std::to_string(i);
    spec.type = i % 5 == 4 ? JointType::prismatic : JointType::revolute;
    spec.parent = parent;
    spec.child = child;
    const Vec4<double> quat(g(rng), g(rng), g(rng), g(rng));
    const Vec3<double> offset = Vec3<double>(g(rng), g(rng), g(rng)) * 0.05;
    spec.X_PJ = i % 3 == 0 ? Transform<double>(Mat3<double>::Identity(), offset)
                           : Transform<double>(quaternion_to_rotation<double>(quat.normalized()), offset);
    spec.axis = i % 2 == 0 ? Vec3<double>::Unit(i % 3) * (i % 4 == 0 ? -1.0 : 1.0)
                           : Vec3<double>(g(rng), g(rng), g(rng)).normalized();
    builder.add_joint(spec);
    parent = child;
  }
  return builder.build();
}

TEST(WorldAlignedJacobian, PathsLongerThanOneSegment) {
  const Mechanism chain = deep_chain(150);
  check_mechanism(chain, 12);
}

TEST(WorldAlignedJacobian, NoAllocationAndBadBody) {
  const Mechanism mech = testing::mixed_tree(9, true);
  MechanismState<double> state(mech);
  std::mt19937 rng(9);
  set_random_state(state, rng);
  Mat6X<double> J(6, mech.nv());
  const BodyId last = mech.num_bodies() - 1;
  {
    robodyn::testing::AllocationCounter counter;
    world_aligned_jacobian(state, last, Vec3<double>(0.1, 0.2, 0.3), J);
    state.update_positions();
    world_aligned_jacobian(state, last, Vec3<double>(0.1, 0.2, 0.3), J);
    EXPECT_EQ(counter.count(), 0u);
  }
  EXPECT_THROW(world_aligned_jacobian(state, mech.num_bodies(), Vec3<double>::Zero(), J), Error);
  EXPECT_THROW(world_aligned_jacobian(state, -1, Vec3<double>::Zero(), J), Error);
}

}  // namespace
}  // namespace robodyn
