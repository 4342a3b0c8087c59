// Every MuJoCo row of robodyn-bench (benchmarks/dynamics/mujoco_rows.h) computes what its
// name says: checked in robodyn's coordinates against MujocoPeer, whose answers come from
// MuJoCo's full pipelines (mj_inverse, mj_forward) and are themselves tested elsewhere.
#include "mujoco_rows.h"

#include <gtest/gtest.h>

#include <vector>

#include "models_dir.h"
#include "atlas_states.h"
#include "peers/mujoco_peer.h"
#include "robodyn/dynamics/world_aligned_jacobian.h"
#include "robodyn/model/urdf_mechanism.h"

namespace robodyn::bench {
namespace {

using peers::MujocoPeer;
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The rows and the peer run the same MuJoCo recursions in a different order of calls;
// results agree to rounding. Values are O(1..1e3); 1e-9 relative to each vector's size
// covers the M^-1 of forward dynamics (cond(M) ~1e5) with a margin, and any wrong call or
// missing stage is off by O(1).
constexpr double kRel = 1e-9;

class MujocoRows : public ::testing::Test {
 protected:
  MujocoPeer peer_{atlas_urdf(), true};
  mjModel* m_ = peer_.model();
  mjData* d_ = peer_.data();
  int nv_ = m_->nv;
  // Two states: the rows run on the first, then on the second (what is checked), so a row
  // that skipped a stage would be left with the first state's data.
  std::vector<DynamicsSample> samples_ = random_floating_samples(nv_ - 6, 2, 99);
  const DynamicsSample& s_ = samples_[1];
  std::vector<double> qpos_[2], qvel_[2];

  void SetUp() override {
    for (int i = 0; i < 2; ++i) {
      qpos_[i].resize(m_->nq);
      qvel_[i].resize(nv_);
      peer_.to_mujoco_qpos(samples_[i].q, qpos_[i].data());
      peer_.to_mujoco_qvel(samples_[i].q, samples_[i].v, qvel_[i].data());
    }
    peer_.set_state(s_.q, s_.v);
  }
  Eigen::Map<Eigen::VectorXd> vec(std::vector<double>& x) {
    return {x.data(), (Eigen::Index)x.size()};
  }
};

TEST_F(MujocoRows, MassMatrix) {
  RowMajor M(nv_, nv_);
  for (int i = 0; i < 2; ++i) mujoco_rows::mass_matrix(m_, d_, qpos_[i].data(), M.data());
  const Eigen::MatrixXd T = peer_.velocity_map(s_.q);
  const Eigen::MatrixXd expected = peer_.mass_matrix();
  EXPECT_LT((T.transpose() * M * T - expected).norm(), kRel * expected.norm());
}

TEST_F(MujocoRows, DynamicsBiasIsInverseDynamicsAtZeroQacc) {
  std::vector<double> bias(nv_);
  for (int i = 0; i < 2; ++i) {
    mujoco_rows::dynamics_bias(m_, d_, qpos_[i].data(), qvel_[i].data(), bias.data());
  }
  // MuJoCo's bias is the force at qacc = 0, i.e. at robodyn's vdot for qacc = 0.
  const std::vector<double> zero(nv_, 0.0);
  const Eigen::VectorXd expected =
      peer_.inverse_dynamics(peer_.from_mujoco_qacc(s_.q, s_.v, zero.data()));
  EXPECT_LT((peer_.from_mujoco_force(s_.q, bias.data()) - expected).norm(), kRel * expected.norm());
}

TEST_F(MujocoRows, InverseDynamics) {
  std::vector<double> qacc(nv_), tau(nv_);
  for (int i = 0; i < 2; ++i) {
    peer_.to_mujoco_qacc(samples_[i].q, samples_[i].v, samples_[i].vdot, qacc.data());
    mujoco_rows::inverse_dynamics(m_, d_, qpos_[i].data(), qvel_[i].data(), qacc.data(),
                                  tau.data());
  }
  const Eigen::VectorXd expected = peer_.inverse_dynamics(s_.vdot);
  EXPECT_LT((peer_.from_mujoco_force(s_.q, tau.data()) - expected).norm(), kRel * expected.norm());
}

TEST_F(MujocoRows, MassMatrixAndBiasEqualTheSeparateRows) {
  RowMajor M(nv_, nv_), M_alone(nv_, nv_);
  std::vector<double> bias(nv_), bias_alone(nv_);
  for (int i = 0; i < 2; ++i) {
    mujoco_rows::mass_matrix_and_bias(m_, d_, qpos_[i].data(), qvel_[i].data(), M.data(),
                                      bias.data());
  }
  mujoco_rows::mass_matrix(m_, d_, qpos_[1].data(), M_alone.data());
  mujoco_rows::dynamics_bias(m_, d_, qpos_[1].data(), qvel_[1].data(), bias_alone.data());
  EXPECT_EQ(M, M_alone);  // the very same calls on the same input: bit-identical
  EXPECT_EQ(vec(bias), vec(bias_alone));
}

TEST_F(MujocoRows, ForwardDynamics) {
  std::vector<double> qfrc(nv_), qacc(nv_), work(nv_);
  for (int i = 0; i < 2; ++i) {
    peer_.to_mujoco_force(samples_[i].q, samples_[i].tau, qfrc.data());
    mujoco_rows::forward_dynamics(m_, d_, qpos_[i].data(), qvel_[i].data(), qfrc.data(),
                                  qacc.data(), work.data());
  }
  const Eigen::VectorXd expected = peer_.forward_dynamics(s_.tau);  // mj_forward
  EXPECT_LT((peer_.from_mujoco_qacc(s_.q, s_.v, qacc.data()) - expected).norm(),
            kRel * expected.norm());
}

TEST_F(MujocoRows, FootJacobianMapsVelocitiesToTheFootTwist) {
  const int foot = peer_.body_id("l_foot");
  std::vector<double> J(6 * nv_);
  for (int i = 0; i < 2; ++i) mujoco_rows::foot_jacobian(m_, d_, qpos_[i].data(), foot, J.data());
  const Eigen::Map<RowMajor> Jr(J.data(), 3, nv_), Jp(J.data() + 3 * nv_, 3, nv_);
  // MuJoCo's own foot velocity through its velocity kinematics (cvel), world orientation.
  mju_copy(d_->qpos, qpos_[1].data(), m_->nq);
  mju_copy(d_->qvel, qvel_[1].data(), nv_);
  mj_forward(m_, d_);
  double twist[6];
  mj_objectVelocity(m_, d_, mjOBJ_XBODY, foot, twist, 0);
  const Eigen::Map<Eigen::VectorXd> qvel(qvel_[1].data(), nv_);
  const Eigen::Vector3d w = Eigen::Map<Eigen::Vector3d>(twist),
                        v = Eigen::Map<Eigen::Vector3d>(twist + 3);
  EXPECT_LT((Jr * qvel - w).norm(), kRel * w.norm());
  EXPECT_LT((Jp * qvel - v).norm(), kRel * v.norm());
}

TEST_F(MujocoRows, FootJacobianRowsComputeTheSameMatrixAsRobodyns) {
  // Both rows give the 6 x nv Jacobian of the foot frame at its origin, world axes, rows
  // [angular; linear]; MuJoCo's columns are in qvel = T v, so robodyn's J = J_mujoco T.
  const int foot = peer_.body_id("l_foot");
  RowMajor J_mujoco(6, nv_);
  mujoco_rows::foot_jacobian(m_, d_, qpos_[0].data(), foot, J_mujoco.data());
  mujoco_rows::foot_jacobian(m_, d_, qpos_[1].data(), foot, J_mujoco.data());
  const Mechanism atlas = mechanism_from_urdf(atlas_urdf(), {.floating = true});
  MechanismState<double> state(atlas);
  state.set_q(s_.q);
  Mat6X<double> J(6, atlas.nv());
  world_aligned_jacobian(state, atlas.find_body("l_foot"), Vec3<double>::Zero(), J);
  const Eigen::MatrixXd expected = J_mujoco * peer_.velocity_map(s_.q);
  EXPECT_LT((J - expected).cwiseAbs().maxCoeff(), 1e-12 * (1 + expected.cwiseAbs().maxCoeff()));
}

}  // namespace
}  // namespace robodyn::bench
