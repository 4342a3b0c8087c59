// Cross-check against MuJoCo 2.2.2 loading the same URDFs (through peers/mujoco_peer.h,
// which maps MuJoCo's free-joint conventions to robodyn's; docs/mujoco_peer.md).
// Agreement to 1e-9 relative: both libraries compute the same quantities in double with
// different algorithms, so they agree to ~1e-13 relative on these O(1–100) values; 1e-9
// leaves room for MuJoCo's own conditioning while catching any convention error.
#include <gtest/gtest.h>

#include "dynamics_test_util.h"
#include "peers/mujoco_peer.h"
#include "robodyn/model/urdf_mechanism.h"
#include "models_dir.h"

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
  // true: the peer recomputes MuJoCo's body inertias from the URDF in double precision;
  // false: MuJoCo's own, stored after a float-precision diagonalization (~1e-8 relative).
  bool exact_inertias;
};

class CrossCheck : public ::testing::TestWithParam<Case> {};

TEST_P(CrossCheck, MassMatrixBiasInverseAndForwardDynamicsAgree) {
  const std::string path = std::string(ROBODYN_MODELS_DIR) + GetParam().urdf;
  const Mechanism mech = mechanism_from_urdf(path, {.floating = GetParam().floating});
  MujocoPeer peer(path, GetParam().floating, peer_joints(mech), GetParam().exact_inertias);
  // Exact inertias: both libraries compute the same numbers in double (measured ~1e-15), so
  // 1e-12 for M, c, τ and 1e-10 for v̇ (M⁻¹ amplifies by cond(M) ~ 1e3). MuJoCo's own
  // inertias differ by ~1e-8 relative per body, measured ≤ 2e-10 in M, c, τ and ≤ 6e-8 in
  // v̇: 1e-9 and 1e-6.
  const double tol = GetParam().exact_inertias ? 1e-12 : 1e-9;
  const double fd_tol = GetParam().exact_inertias ? 1e-10 : 1e-6;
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
    EXPECT_LT(relative(result.mass_matrix, peer.mass_matrix()), tol);
    EXPECT_LT(relative(result.bias, peer.dynamics_bias()), tol);
    VecX<double> vdot(mech.nv()), tau(mech.nv());
    for (int i = 0; i < mech.nv(); ++i) vdot[i] = n(rng);
    inverse_dynamics(state, result, vdot, tau);
    EXPECT_LT(relative(tau, peer.inverse_dynamics(vdot)), tol);
    forward_dynamics_aba(state, result, tau);
    const VecX<double> mj_vdot = peer.forward_dynamics(tau);
    EXPECT_LT(relative(result.vdot, mj_vdot), fd_tol);
    EXPECT_LT(relative(result.vdot, vdot), 1e-10);  // robodyn alone: ID then FD
    EXPECT_NEAR(kinetic_energy(state), peer.kinetic_energy(), 1e-9 * (1 + peer.kinetic_energy()));
  }
}

INSTANTIATE_TEST_SUITE_P(Models, CrossCheck,
                         ::testing::Values(Case{"/atlas/atlas.urdf", true, true}, Case{"/atlas/atlas.urdf", false, true},
                                           Case{"/rbd_test_urdf/Acrobot.urdf", false, true},
                                           Case{"/atlas/atlas.urdf", true, false}, Case{"/atlas/atlas.urdf", false, false}),
                         [](const auto& info) {
                           std::string name = info.param.urdf;
                           name = name.substr(name.rfind('/') + 1);
                           name = name.substr(0, name.find('.'));
                           return name + (info.param.floating ? "Floating" : "Fixed") +
                                  (info.param.exact_inertias ? "" : "MujocoInertias");
                         });

}  // namespace
}  // namespace robodyn
