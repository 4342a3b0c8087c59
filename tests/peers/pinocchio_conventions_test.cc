// Pinocchio's rows of robodyn-bench compute what robodyn's rows compute (built only with
// -DROBODYN_PINOCCHIO_DIR): on floating-base Atlas, for states of the benchmark's pool
// converted by PinocchioPeer, robodyn's M, c, τ, v̇ (the four, to 1e-10), the
// centroidal momentum matrix, the foot Jacobian and the RNEA and ABA derivatives equal
// Pinocchio's, mapped back through the permutation of pinocchio_peer.h. Pinocchio is an
// independent implementation (its own URDF parser, its own conventions), so a wrong
// conversion, a wrong row or a wrong robodyn algorithm all show here.
#include <gtest/gtest.h>

#include "models_dir.h"
#include "atlas_states.h"
#include "peers/pinocchio_peer.h"
#include "robodyn/dynamics/dynamics.h"
#include "robodyn/dynamics/world_aligned_jacobian.h"
#include "robodyn/model/urdf_mechanism.h"

namespace robodyn::bench {
namespace {

using peers::PinocchioPeer;

// max |a - b| / (1 + max |b|): entries of Atlas's matrices reach 1e3 (∂v̇/∂q), so a
// relative measure keeps one tolerance for all; agreement is ~1e-14 when the rows match.
double error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
}

class PinocchioConventions : public ::testing::Test {
 protected:
  Mechanism mech_ = mechanism_from_urdf(atlas_urdf(), {.floating = true});
  PinocchioPeer peer_{atlas_urdf(), true, mech_};
  MechanismState<double> state_{mech_};
  DynamicsResult<double> result_{mech_};
  // Four states of the benchmark's own pool (the same seed and draws).
  std::vector<DynamicsSample> samples_ = random_floating_samples(mech_.nv() - 6, 4);

  void set(const DynamicsSample& s) {
    state_.set_q(s.q);
    state_.set_v(s.v);
  }
};

TEST_F(PinocchioConventions, SameModel) {
  EXPECT_EQ(peer_.nv(), mech_.nv());
  EXPECT_EQ(peer_.nq(), mech_.nq());  // Atlas has no continuous joint
  EXPECT_NO_THROW(peer_.frame_id("l_foot"));
  EXPECT_THROW(peer_.frame_id("no_such_link"), Error);
}

TEST_F(PinocchioConventions, MassMatrixBiasInverseAndForwardDynamics) {
  for (const DynamicsSample& s : samples_) {
    set(s);
    const Eigen::VectorXd q = peer_.to_pinocchio_q(s.q), v = peer_.to_pinocchio_v(s.v);
    mass_matrix(state_, result_.mass_matrix);
    EXPECT_LT(error(result_.mass_matrix, peer_.from_pinocchio_vv(peer_.mass_matrix(q))), 1e-10);
    VecX<double> bias(mech_.nv()), tau(mech_.nv());
    dynamics_bias(state_, result_, bias);
    EXPECT_LT(error(bias, peer_.from_pinocchio_v(peer_.dynamics_bias(q, v))), 1e-10);
    inverse_dynamics(state_, result_, s.vdot, tau);
    EXPECT_LT(error(tau, peer_.from_pinocchio_v(peer_.inverse_dynamics(q, v, peer_.to_pinocchio_v(s.vdot)))), 1e-10);
    forward_dynamics_aba(state_, result_, s.tau);
    const Eigen::VectorXd vdot = peer_.from_pinocchio_v(peer_.forward_dynamics_aba(q, v, peer_.to_pinocchio_v(s.tau)));
    EXPECT_LT(error(result_.vdot, vdot), 1e-10);
    mass_matrix_and_bias(state_, result_);
    const Eigen::VectorXd c = peer_.from_pinocchio_v(peer_.mass_matrix_and_bias(q, v));
    EXPECT_LT(error(result_.bias, c), 1e-10);
  }
}

TEST_F(PinocchioConventions, MassMatrixRowFillsTheLowerTriangle) {
  const Eigen::VectorXd q = peer_.to_pinocchio_q(samples_[0].q);
  const Eigen::MatrixXd M = peer_.mass_matrix(q);
  EXPECT_EQ(M, M.transpose());
  EXPECT_GT(M.triangularView<Eigen::StrictlyLower>().toDenseMatrix().cwiseAbs().maxCoeff(), 0.1);
}

TEST_F(PinocchioConventions, CentroidalMomentumMatrixAndFootJacobian) {
  const BodyId foot = mech_.find_body("l_foot");
  const std::size_t foot_frame = peer_.frame_id("l_foot");
  for (const DynamicsSample& s : samples_) {
    set(s);
    const Eigen::VectorXd q = peer_.to_pinocchio_q(s.q);
    Mat6X<double> A(6, mech_.nv()), J(6, mech_.nv());
    centroidal_momentum_matrix(state_, A);
    EXPECT_LT(error(A, peer_.from_pinocchio_6v(peer_.momentum_matrix(q))), 1e-10);
    world_aligned_jacobian(state_, foot, Vec3<double>::Zero(), J);
    Eigen::Matrix<double, 6, Eigen::Dynamic> J_pin = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, mech_.nv());
    peer_.foot_jacobian(q, foot_frame, J_pin);
    EXPECT_LT(error(J, peer_.from_pinocchio_6v(J_pin)), 1e-12);
    EXPECT_GT(J.cwiseAbs().maxCoeff(), 0.5);  // not trivially zero
  }
}

TEST_F(PinocchioConventions, RneaAndAbaDerivatives) {
  InverseDynamicsDerivatives<double> id(mech_);
  ForwardDynamicsDerivatives<double> fd(mech_);
  for (const DynamicsSample& s : samples_) {
    set(s);
    const Eigen::VectorXd q = peer_.to_pinocchio_q(s.q), v = peer_.to_pinocchio_v(s.v);
    inverse_dynamics_derivatives(state_, s.vdot, id);
    peer_.rnea_derivatives(q, v, peer_.to_pinocchio_v(s.vdot));
    EXPECT_LT(error(id.dtau_dq, peer_.from_pinocchio_vv(peer_.dtau_dq())), 1e-10);
    EXPECT_LT(error(id.dtau_dv, peer_.from_pinocchio_vv(peer_.dtau_dv())), 1e-10);
    set(s);
    forward_dynamics_derivatives(state_, s.tau, fd);
    peer_.aba_derivatives(q, v, peer_.to_pinocchio_v(s.tau));
    EXPECT_LT(error(fd.dvdot_dq, peer_.from_pinocchio_vv(peer_.ddq_dq())), 1e-10);
    EXPECT_LT(error(fd.dvdot_dv, peer_.from_pinocchio_vv(peer_.ddq_dv())), 1e-10);
    EXPECT_LT(error(fd.dvdot_dtau, peer_.from_pinocchio_vv(peer_.minv())), 1e-10);
  }
}

}  // namespace
}  // namespace robodyn::bench
