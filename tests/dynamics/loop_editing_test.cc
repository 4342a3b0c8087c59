// Edited mechanisms have the same dynamics (mechanism_editing.h): a tree, its maximal-
// coordinate version (every joint a loop joint, solved by constrained_forward_dynamics) and
// its re-rooted versions give the same world-frame body accelerations for the same state and
// joint torques (1e-9: the constrained solve goes through A = K M⁻¹ Kᵀ, whose condition
// number on these trees is ~1e6, so 1e-9 leaves a margin of ~1e3 over the rounding seen,
// ~1e-12); attach then submechanism gives back the original dynamics.
#include <gtest/gtest.h>

#include <map>

#include "dynamics_test_util.h"
#include "robodyn/dynamics/loop_constraints.h"
#include "robodyn/model/mechanism_editing.h"
#include "robodyn/model/urdf_mechanism.h"
#include "models_dir.h"

namespace robodyn {
namespace {

using testing::mixed_tree;

// World spatial acceleration (world coordinates, about the origin) of every body, by name.
std::map<std::string, Vec6<double>> body_accelerations(MechanismState<double>& state, const VecX<double>& vdot) {
  const Mechanism& m = state.mechanism();
  std::map<std::string, Vec6<double>> out;
  Mat6X<double> J;
  for (BodyId b = 1; b < m.num_bodies(); ++b) {
    geometric_jacobian(state, b, 0, J);
    out[m.body(b).name] = J * vdot + state.bias_acceleration_W(b).vector();
  }
  return out;
}

void expect_same_accelerations(const std::map<std::string, Vec6<double>>& a,
                               const std::map<std::string, Vec6<double>>& b, double tol) {
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, acc] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_LT((acc - b.at(name)).norm(), tol * (1 + acc.norm())) << name;
  }
}

VecX<double> random_vector(int n, std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  VecX<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = normal(rng);
  return x;
}

// Tree joint torques as forces on the maximal-coordinate floating joints: joint j pushes its
// child with the wrench S τ_j (child frame) and its parent with the opposite one.
VecX<double> maximal_torques(const Mechanism& tree, MechanismState<double>& tree_state, const VecX<double>& tau,
                             const Mechanism& mc) {
  VecX<double> out = VecX<double>::Zero(mc.nv());
  for (const Joint& j : tree.joints()) {
    if (j.nv == 0) continue;
    const Force<double> f_C(Vec6<double>(j.S.leftCols(j.nv) * tau.segment(j.v_index, j.nv)));
    const int c = mc.body_v_index()[mc.find_body(tree.body(j.child).name)];
    out.segment<6>(c) += f_C.vector();
    if (j.parent == 0) continue;
    const Transform<double> X_PC = tree_state.X_WB(j.parent).inverse() * tree_state.X_WB(j.child);
    const int p = mc.body_v_index()[mc.find_body(tree.body(j.parent).name)];
    out.segment<6>(p) -= transform(f_C, X_PC).vector();
  }
  return out;
}

TEST(LoopEditing, TreeAndMaximalCoordinatesGiveTheSameAccelerations) {
  for (bool floating : {false, true}) {
    const Mechanism tree = mixed_tree(21, floating);
    StateMap map;
    const Mechanism mc = maximal_coordinates(tree, &map);
    ASSERT_TRUE(map.undetermined_joints().empty());
    std::mt19937 rng(4);
    MechanismState<double> s1(tree), s2(mc);
    set_random_state(s1, rng);
    const VecX<double> tau = random_vector(tree.nv(), rng);
    DynamicsResult<double> r1(tree), r2(mc);
    forward_dynamics_cholesky(s1, r1, tau);
    VecX<double> q2, v2;
    map.apply(s1.q(), s1.v(), q2, v2);
    s2.set_q(q2);
    s2.set_v(v2);
    ConstrainedDynamicsWorkspace<double> w(mc);
    constrained_forward_dynamics(s2, r2, maximal_torques(tree, s1, tau, mc), w, {.stabilize = false});
    EXPECT_LT(w.e.norm(), 1e-12);          // the map closes every loop
    EXPECT_LT((w.K * v2).norm(), 1e-12);   // and gives consistent velocities
    EXPECT_EQ(w.rank, tree.nv() > 0 ? mc.nv() - tree.nv() : 0);
    expect_same_accelerations(body_accelerations(s1, r1.vdot), body_accelerations(s2, r2.vdot), 1e-9);
  }
}

TEST(LoopEditing, RerootedFloatingAtlasGivesTheSameWorldAccelerations) {
  const Mechanism atlas = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf", {.floating = true});
  for (const char* foot : {"l_foot", "r_hand"}) {
    StateMap map;
    const Mechanism r = reroot(atlas, foot, &map);
    ASSERT_TRUE(map.undetermined_joints().empty());
    EXPECT_TRUE(r.loop_joints().empty());
    std::mt19937 rng(8);
    MechanismState<double> s1(atlas), s2(r);
    set_random_state(s1, rng);
    VecX<double> tau = random_vector(atlas.nv(), rng);
    tau.head<6>().setZero();  // nothing drives the floating base
    VecX<double> q2, v2, tau2 = VecX<double>::Zero(r.nv());
    map.apply(s1.q(), s1.v(), q2, v2);
    s2.set_q(q2);
    s2.set_v(v2);
    for (const Joint& j : atlas.joints())  // reversed joints keep q, v, so τ too (same power)
      if (j.type == JointType::revolute) tau2[r.joint(r.find_joint(j.name)).v_index] = tau[j.v_index];
    DynamicsResult<double> r1(atlas), r2(r);
    forward_dynamics_cholesky(s1, r1, tau);
    forward_dynamics_aba(s2, r2, tau2);
    expect_same_accelerations(body_accelerations(s1, r1.vdot), body_accelerations(s2, r2.vdot), 1e-9);
  }
}

TEST(LoopEditing, RerootedFixedBaseKeepsItsRootAsALoopJoint) {
  const Mechanism chain = testing::chain_tree(5);
  // The deepest body, and the joint from the world on its path (it becomes the loop joint).
  BodyId leaf_id = 1;
  auto depth = [&](BodyId b) { int d = 0; for (; b > 0; b = chain.parent_body(b)) ++d; return d; };
  for (BodyId b = 1; b < chain.num_bodies(); ++b)
    if (depth(b) > depth(leaf_id)) leaf_id = b;
  BodyId root = leaf_id;
  while (chain.parent_body(root) != 0) root = chain.parent_body(root);
  const Joint& root_joint = chain.joint(chain.body(root).joint);
  ASSERT_GE(depth(leaf_id), 3);
  const std::string leaf = chain.body(leaf_id).name;
  StateMap map;
  const Mechanism r = reroot(chain, leaf, &map);
  ASSERT_EQ(r.loop_joints().size(), 1u);
  std::mt19937 rng(2);
  MechanismState<double> s1(chain), s2(r);
  set_random_state(s1, rng);
  VecX<double> tau = random_vector(chain.nv(), rng);
  tau[root_joint.v_index] = 0;  // the old root joint becomes an (unactuated) loop joint
  VecX<double> q2, v2, tau2 = VecX<double>::Zero(r.nv());
  map.apply(s1.q(), s1.v(), q2, v2);
  s2.set_q(q2);
  s2.set_v(v2);
  for (const Joint& j : chain.joints())
    if (j.nv == 1 && j.name != root_joint.name) tau2[r.joint(r.find_joint(j.name)).v_index] = tau[j.v_index];
  DynamicsResult<double> r1(chain), r2(r);
  forward_dynamics_cholesky(s1, r1, tau);
  ConstrainedDynamicsWorkspace<double> w(r);
  constrained_forward_dynamics(s2, r2, tau2, w, {.stabilize = false});
  EXPECT_LT(w.e.norm(), 1e-12);
  expect_same_accelerations(body_accelerations(s1, r1.vdot), body_accelerations(s2, r2.vdot), 1e-9);
}

TEST(LoopEditing, AttachThenSubmechanismGivesBackTheOriginalDynamics) {
  const Mechanism arm = testing::chain_tree(9);
  MechanismBuilder b("cart");
  const BodyId c = b.add_body("cart", SpatialInertia<double>::from_com(5, {0, 0, 0.1}, Mat3<double>::Identity()));
  JointSpec rail;
  rail.name = "rail";
  rail.type = JointType::prismatic;
  rail.child = c;
  b.add_joint(rail);
  const Mechanism cart = b.build();
  AttachOptions o;
  o.X_BW.p = Vec3<double>(0.1, -0.2, 0.3);  // a translation keeps gravity's direction in the cart frame
  o.prefix = "arm_";
  StateMap attach_map, sub_map;
  const Mechanism both = attach(cart, "cart", arm, o, &attach_map);
  const Mechanism back = submechanism(both, "cart", &sub_map);
  ASSERT_EQ(back.nv(), arm.nv());
  std::mt19937 rng(6);
  MechanismState<double> s_arm(arm), s_back(back);
  set_random_state(s_arm, rng);
  VecX<double> q_both(both.nq()), v_both(both.nv()), q_back, v_back;
  VecX<double> q_src(cart.nq() + arm.nq()), v_src(cart.nv() + arm.nv());
  q_src << 0.7, s_arm.q();
  v_src << 0.0, s_arm.v();
  attach_map.apply(q_src, v_src, q_both, v_both);
  sub_map.apply(q_both, v_both, q_back, v_back);
  s_back.set_q(q_back);
  s_back.set_v(v_back);
  const VecX<double> tau = random_vector(arm.nv(), rng);
  VecX<double> tau_back(back.nv());
  for (int i = 0; i < arm.nv(); ++i) tau_back[back.joint(back.find_joint("arm_" + arm.joint(arm.dof_body()[i] - 1).name)).v_index] = tau[i];
  DynamicsResult<double> r1(arm), r2(back);
  forward_dynamics_cholesky(s_arm, r1, tau);
  forward_dynamics_cholesky(s_back, r2, tau_back);
  for (int i = 0; i < arm.nv(); ++i) {
    const int i2 = back.joint(back.find_joint("arm_" + arm.joint(arm.dof_body()[i] - 1).name)).v_index;
    EXPECT_NEAR(r1.vdot[i], r2.vdot[i2], 1e-9 * (1 + std::abs(r1.vdot[i])));
  }
}

}  // namespace
}  // namespace robodyn
