// The identities of docs/design.md#tests on random trees of every joint type, fixed and floating base.
// Tolerances: the random mechanisms have O(1) masses, lengths and velocities, so every
// quantity is O(1)–O(100); 1e-9 absolute leaves ≥ 1000× headroom over accumulated rounding
// in these O(n²)-flop computations, while any modelling error shows up at O(1).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "dynamics_test_util.h"

namespace robodyn {
namespace {

using testing::chain_tree;
using testing::derivative;
using testing::mixed_tree;
using testing::to_dual;

constexpr double kTol = 1e-9;

class Identities : public ::testing::TestWithParam<std::tuple<int, bool>> {
 protected:
  void SetUp() override {
    const auto [seed, floating] = GetParam();
    mechanism_ = std::make_unique<Mechanism>(mixed_tree(seed, floating));
    state_ = std::make_unique<MechanismState<double>>(*mechanism_);
    std::mt19937 rng(seed);
    set_random_state(*state_, rng);
  }
  std::unique_ptr<Mechanism> mechanism_;
  std::unique_ptr<MechanismState<double>> state_;
};

TEST_P(Identities, KineticEnergyIsHalfVMV) {
  MatX<double> M(mechanism_->nv(), mechanism_->nv());
  mass_matrix(*state_, M);
  const VecX<double>& v = state_->v();
  EXPECT_NEAR(0.5 * v.dot(M * v), kinetic_energy(*state_), kTol);
  // M symmetric positive definite.
  EXPECT_LT((M - M.transpose()).norm(), kTol);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatX<double>>(M).eigenvalues().minCoeff(), 0.0);
}

TEST_P(Identities, MassMatrixIsDerivativeOfInverseDynamicsInVdot) {
  const int nv = mechanism_->nv();
  MatX<double> M(nv, nv);
  mass_matrix(*state_, M);
  MechanismState<Dual> dual_state(*mechanism_);
  dual_state.set_q(to_dual(state_->q()));
  dual_state.set_v(to_dual(state_->v()));
  DynamicsResult<Dual> result(*mechanism_);
  VecX<Dual> vdot = VecX<Dual>::Zero(nv), tau(nv);
  for (int k = 0; k < nv; ++k) {
    vdot.setZero();
    vdot[k] = Dual(0.0, 1.0);
    inverse_dynamics(dual_state, result, vdot, tau);
    EXPECT_LT((derivative(tau) - M.col(k)).norm(), kTol) << "column " << k;
  }
}

TEST_P(Identities, ForwardDynamicsBothWaysInvertInverseDynamics) {
  const int nv = mechanism_->nv();
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  VecX<double> tau(nv);
  for (int i = 0; i < nv; ++i) tau[i] = n(rng);
  std::vector<Force<double>> wrenches(mechanism_->num_bodies());
  for (auto& w : wrenches) w = Force<double>(Vec3<double>(n(rng), n(rng), n(rng)), Vec3<double>(n(rng), n(rng), n(rng)));
  DynamicsResult<double> result(*mechanism_);
  forward_dynamics_cholesky(*state_, result, tau, wrenches);
  const VecX<double> vdot_chol = result.vdot;
  forward_dynamics_aba(*state_, result, tau, wrenches);
  EXPECT_LT((result.vdot - vdot_chol).norm(), kTol * (1 + vdot_chol.norm()));
  VecX<double> tau_back(nv);
  inverse_dynamics(*state_, result, vdot_chol, tau_back, wrenches);
  EXPECT_LT((tau_back - tau).norm(), kTol);
  // And M v̇ + c reproduces τ with the dense matrices.
  mass_matrix_and_bias(*state_, result, wrenches);
  EXPECT_LT((result.mass_matrix * vdot_chol + result.bias - tau).norm(), kTol);
}

TEST_P(Identities, MomentumMatrixTimesVIsMomentum) {
  Mat6X<double> A, A_G;
  momentum_matrix(*state_, A);
  EXPECT_LT((A * state_->v() - momentum(*state_).vector()).norm(), kTol);
  centroidal_momentum_matrix(*state_, A_G);
  const Vec3<double> c = center_of_mass(*state_);
  const Momentum<double> h = momentum(*state_);
  Vec6<double> h_G;
  h_G << h.ang - c.cross(h.lin), h.lin;
  EXPECT_LT((A_G * state_->v() - h_G).norm(), kTol);
  EXPECT_LT((center_of_mass_velocity(*state_) * mechanism_->total_mass() - h.lin).norm(), kTol);
}

class FloatingIdentities : public Identities {};

TEST_P(FloatingIdentities, MomentumRateEqualsExternalWrenchesPlusGravity) {
  // For a floating base the root joint's inverse-dynamics wrench must vanish when the
  // dynamics are consistent: ḣ = Σ w_ext + gravity wrench + root joint wrench. With the
  // forward dynamics at τ = 0 on the root, ḣ = A v̇ + Ȧv must equal Σ w + (c × m g, m g)
  // up to the root wrench, which is zero for a floating root (it transmits nothing).
  const int nv = mechanism_->nv();
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  VecX<double> tau(nv);
  for (int i = 0; i < nv; ++i) tau[i] = n(rng);
  tau.head<6>().setZero();  // no actuation on the floating joint
  std::vector<Force<double>> wrenches(mechanism_->num_bodies());
  Force<double> total;
  for (size_t b = 1; b < wrenches.size(); ++b) {
    wrenches[b] = Force<double>(Vec3<double>(n(rng), n(rng), n(rng)), Vec3<double>(n(rng), n(rng), n(rng)));
    total += wrenches[b];
  }
  DynamicsResult<double> result(*mechanism_);
  forward_dynamics_aba(*state_, result, tau, wrenches);
  Mat6X<double> A;
  momentum_matrix(*state_, A);
  const Vec6<double> hdot = A * result.vdot + momentum_rate_bias(*state_).vector();
  const double m = mechanism_->total_mass();
  const Vec3<double> g = mechanism_->gravity();
  const Vec3<double> c = center_of_mass(*state_);
  Vec6<double> expected = total.vector();
  expected.head<3>() += c.cross(m * g);
  expected.tail<3>() += m * g;
  EXPECT_LT((hdot - expected).norm(), kTol * 10);
}

INSTANTIATE_TEST_SUITE_P(RandomTrees, Identities,
                         ::testing::Combine(::testing::Values(1, 2, 3), ::testing::Bool()));
// Momentum balance needs a floating base (a fixed base takes an unknown reaction wrench).
INSTANTIATE_TEST_SUITE_P(RandomFloatingTrees, FloatingIdentities,
                         ::testing::Combine(::testing::Values(1, 2, 3), ::testing::Values(true)));

TEST(IdentitiesQ, CoriolisSkewSymmetryAndGravityGradient) {
  for (int seed : {11, 12}) {
    const Mechanism mech = chain_tree(seed);
    const int nv = mech.nv();
    ASSERT_EQ(mech.nq(), nv);
    MechanismState<double> state(mech);
    std::mt19937 rng(seed);
    set_random_state(state, rng);
    // Ṁ = Σ ∂M/∂q_i q̇_i with q̇ = v: one dual sweep along v.
    MechanismState<Dual> ds(mech);
    VecX<Dual> q = to_dual(state.q());
    for (int i = 0; i < nv; ++i) q[i].d = state.v()[i];
    ds.set_q(q);
    ds.set_v(to_dual(state.v()));
    MatX<Dual> Md(nv, nv);
    mass_matrix(ds, Md);
    MatX<double> Mdot(nv, nv);
    for (int i = 0; i < nv; ++i)
      for (int j = 0; j < nv; ++j) Mdot(i, j) = Md(i, j).d;
    // C = ½ ∂c/∂v (c quadratic in v), column by column.
    MatX<double> C(nv, nv);
    DynamicsResult<Dual> result(mech);
    VecX<Dual> c(nv);
    ds.set_q(to_dual(state.q()));
    for (int k = 0; k < nv; ++k) {
      VecX<Dual> v = to_dual(state.v());
      v[k].d = 1.0;
      ds.set_v(v);
      dynamics_bias(ds, result, c);
      C.col(k) = 0.5 * derivative(c);
    }
    const MatX<double> N = Mdot - 2 * C;
    EXPECT_LT((N + N.transpose()).norm(), kTol) << "seed " << seed;
    EXPECT_GT(N.norm(), 1e-3);  // the check is not vacuous

    // Gravity term = ∂V/∂q at v = 0.
    VecX<double> g(nv);
    state.set_v(VecX<double>::Zero(nv));
    DynamicsResult<double> r(mech);
    dynamics_bias(state, r, g);
    ds.set_v(VecX<Dual>::Zero(nv));
    for (int k = 0; k < nv; ++k) {
      VecX<Dual> qk = to_dual(state.q());
      qk[k].d = 1.0;
      ds.set_q(qk);
      EXPECT_NEAR(gravitational_potential_energy(ds).d, g[k], kTol) << "coordinate " << k;
    }
  }
}

TEST(IdentitiesJacobian, JacobianTimesVIsRelativeTwistAndPointVelocity) {
  const Mechanism mech = mixed_tree(5, true);
  MechanismState<double> state(mech);
  std::mt19937 rng(5);
  set_random_state(state, rng);
  Mat6X<double> J;
  for (BodyId body = 1; body < mech.num_bodies(); ++body)
    for (BodyId base : {0, 1, mech.num_bodies() - 1}) {
      geometric_jacobian(state, body, base, J);
      const Motion<double> rel = state.V_WB(body) - state.V_WB(base);
      EXPECT_LT((J * state.v() - rel.vector()).norm(), kTol);
    }
  const BodyId b = mech.num_bodies() - 1;
  const Vec3<double> p_B(0.1, -0.2, 0.3);
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jp;
  point_jacobian(state, b, p_B, Jp);
  const Vec3<double> p = state.X_WB(b).transform_point(p_B);
  const Motion<double>& V = state.V_WB(b);
  EXPECT_LT((Jp * state.v() - (V.lin + V.ang.cross(p))).norm(), kTol);
  // J̇v of the point by a dual sweep: d/dt(Jp v) at v̇ = 0 with q̇ from v.
  MechanismState<Dual> ds(mech);
  VecX<Dual> q = to_dual(state.q());
  VecX<double> qdot(mech.nq());
  for (const Joint& j : mech.joints())
    velocity_to_configuration_derivative(j, state.q().data() + j.q_index, state.v().data() + j.v_index,
                                         qdot.data() + j.q_index);
  for (int i = 0; i < mech.nq(); ++i) q[i].d = qdot[i];
  ds.set_q(q);
  ds.set_v(to_dual(state.v()));
  Eigen::Matrix<Dual, 3, Eigen::Dynamic> Jpd;
  point_jacobian(ds, b, Vec3<Dual>(p_B.cast<Dual>()), Jpd);
  const Eigen::Matrix<Dual, 3, 1> vp = Jpd * to_dual(state.v());
  const Vec3<double> expected(vp[0].d, vp[1].d, vp[2].d);
  EXPECT_LT((point_jacobian_dot_times_v(state, b, p_B) - expected).norm(), 1e-8);
}

}  // namespace
}  // namespace robodyn

namespace robodyn {
namespace {

// Directional derivative along the motion: q(t) with q̇ from v (every joint type).
MechanismState<Dual> moving_state(const Mechanism& mech, const MechanismState<double>& state) {
  MechanismState<Dual> ds(mech);
  VecX<double> qdot(mech.nq());
  for (const Joint& j : mech.joints())
    velocity_to_configuration_derivative(j, state.q().data() + j.q_index, state.v().data() + j.v_index,
                                         qdot.data() + j.q_index);
  VecX<Dual> q(mech.nq());
  for (int i = 0; i < mech.nq(); ++i) q[i] = Dual(state.q()[i], qdot[i]);
  ds.set_q(q);
  ds.set_v(testing::to_dual(state.v()));
  return ds;
}

TEST(IdentitiesAllJoints, GravityTermIsPotentialGradientAndCentroidalBiasIsADot) {
  for (bool floating : {false, true}) {
    const Mechanism mech = testing::mixed_tree(31, floating);
    MechanismState<double> state(mech);
    std::mt19937 rng(31);
    set_random_state(state, rng);
    MechanismState<Dual> ds = moving_state(mech, state);
    // g(q)ᵀ v = d/dt V(q(t)): the gravity term is the potential's gradient in v-coordinates.
    MechanismState<double> still(mech);
    still.set_q(state.q());
    DynamicsResult<double> r(mech);
    VecX<double> g(mech.nv());
    dynamics_bias(still, r, g);
    EXPECT_NEAR(g.dot(state.v()), gravitational_potential_energy(ds).d, 1e-9);
    // Ȧ_G v: the time derivative of A_G(q(t)) v at fixed v.
    Mat6X<Dual> A;
    centroidal_momentum_matrix(ds, A);
    const Eigen::Matrix<Dual, 6, 1> h = A * testing::to_dual(state.v());
    Vec6<double> hdot;
    for (int i = 0; i < 6; ++i) hdot[i] = h[i].d;
    EXPECT_LT((centroidal_momentum_rate_bias(state).vector() - hdot).norm(), 1e-8);
    // And the world-origin version likewise.
    momentum_matrix(ds, A);
    const Eigen::Matrix<Dual, 6, 1> h0 = A * testing::to_dual(state.v());
    for (int i = 0; i < 6; ++i) hdot[i] = h0[i].d;
    EXPECT_LT((momentum_rate_bias(state).vector() - hdot).norm(), 1e-8);
  }
}

}  // namespace
}  // namespace robodyn
