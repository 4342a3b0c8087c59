// Cross-check against MuJoCo 2.2.2 loading the same URDFs (through peers/mujoco_peer.h,
// which maps MuJoCo's free-joint conventions to robodyn's; docs/mujoco_peer.md).
// Agreement to 1e-9 relative: both libraries compute the same quantities in double with
// different algorithms, so they agree to ~1e-13 relative on these O(1–100) values; 1e-9
// leaves room for MuJoCo's own conditioning while catching any convention error.
#include <gtest/gtest.h>

#include "dynamics_test_util.h"
#include "peers/mujoco_peer.h"
#include "robodyn/model/urdf_mechanism.h"

namespace robodyn {
namespace {

using peers::MujocoPeer;
using peers::PeerJoint;

std::vector<PeerJoint> peer_joints(const Mechanism& m) {
  std::vector<PeerJoint> out;
  for (const Joint& j : m.joints()) {
    if (j.nv == 0) continue;
    const auto kind = j.type == JointType::floating    ? PeerJoint::Kind::floating
                      : j.type == JointType::prismatic ? PeerJoint::Kind::prismatic
                                                       : PeerJoint::Kind::revolute;
    out.push_back({j.name, kind});
  }
  return out;
}

double relative(const MatX<double>& a, const MatX<double>& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

struct Case {
  const char* urdf;
  bool floating;
};

class CrossCheck : public ::testing::TestWithParam<Case> {};

TEST_P(CrossCheck, MassMatrixBiasInverseAndForwardDynamicsAgree) {
  const std::string path = std::string(ROBODYN_MODELS_DIR) + GetParam().urdf;
  const Mechanism mech = mechanism_from_urdf(path, {.floating = GetParam().floating});
  MujocoPeer peer(path, GetParam().floating, peer_joints(mech));
  ASSERT_EQ(peer.nv(), mech.nv());
  ASSERT_EQ(peer.nq(), mech.nq());
  MechanismState<double> state(mech);
  DynamicsResult<double> result(mech);
  std::mt19937 rng(21);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    set_random_state(state, rng);
    peer.set_state(state.q(), state.v());
    mass_matrix_and_bias(state, result);
    EXPECT_LT(relative(result.mass_matrix, peer.mass_matrix()), 1e-9);
    EXPECT_LT(relative(result.bias, peer.dynamics_bias()), 1e-9);
    VecX<double> vdot(mech.nv()), tau(mech.nv());
    for (int i = 0; i < mech.nv(); ++i) vdot[i] = n(rng);
    inverse_dynamics(state, result, vdot, tau);
    EXPECT_LT(relative(tau, peer.inverse_dynamics(vdot)), 1e-9);
    forward_dynamics_aba(state, result, tau);
    const VecX<double> mj_vdot = peer.forward_dynamics(tau);
    EXPECT_LT(relative(result.vdot, mj_vdot), 1e-8);  // M⁻¹ amplifies by cond(M) ~ 1e3
    EXPECT_LT(relative(result.vdot, vdot), 1e-8);
    EXPECT_NEAR(kinetic_energy(state), peer.kinetic_energy(), 1e-9 * (1 + peer.kinetic_energy()));
  }
}

INSTANTIATE_TEST_SUITE_P(Models, CrossCheck,
                         ::testing::Values(Case{"/atlas/atlas.urdf", true}, Case{"/atlas/atlas.urdf", false},
                                           Case{"/rbd_test_urdf/Acrobot.urdf", false}),
                         [](const auto& info) {
                           std::string name = info.param.urdf;
                           name = name.substr(name.rfind('/') + 1);
                           name = name.substr(0, name.find('.'));
                           return name + (info.param.floating ? "Floating" : "Fixed");
                         });

}  // namespace
}  // namespace robodyn
