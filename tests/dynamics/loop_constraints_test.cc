// Loop joints: a planar four-bar (redundant constraints: 5 per revolute loop, 2 independent)
// and the Strandbeest's 42 loops. Checks: loop closure by Levenberg–Marquardt to 1e-9, and the
// constrained dynamics satisfy M v̇ + c + Kᵀλ = τ and K v̇ = −k (1e-8: O(10) entries, a
// rank-revealing solve with threshold 1e-10 on A = K M⁻¹ Kᵀ).
#include <gtest/gtest.h>

#include <Eigen/SVD>

#include "allocation_counter.h"
#include "four_bar_mechanism.h"
#include "dynamics_test_util.h"
#include "robodyn/dynamics/loop_constraints.h"
#include "robodyn/model/urdf_mechanism.h"
#include "models_dir.h"

namespace robodyn {
namespace {

Mechanism four_bar(double coupler_length = 2.0, double rocker_length = 1.5) {
  return testing::four_bar_mechanism(coupler_length, rocker_length);
}

double loop_error(MechanismState<double>& state) {
  MatX<double> K;
  VecX<double> k, e;
  loop_constraints(state, K, k, e);
  return e.norm();
}

// v with K v = 0: a random combination of K's null space.
VecX<double> consistent_velocity(MechanismState<double>& state, std::mt19937& rng) {
  MatX<double> K;
  VecX<double> k, e;
  loop_constraints(state, K, k, e);
  Eigen::JacobiSVD<MatX<double>> svd(K, Eigen::ComputeFullV);
  const int rank = static_cast<int>((svd.singularValues().array() > 1e-9).count());
  std::normal_distribution<double> n(0.0, 1.0);
  VecX<double> v = VecX<double>::Zero(K.cols());
  for (int c = rank; c < K.cols(); ++c) v += svd.matrixV().col(c) * n(rng);
  return v;
}

void expect_constrained_dynamics_hold(const Mechanism& m, MechanismState<double>& state, std::mt19937& rng,
                                      double tol = 1e-8) {
  state.set_v(consistent_velocity(state, rng));
  std::normal_distribution<double> n(0.0, 1.0);
  VecX<double> tau(m.nv()), lambda;
  for (int i = 0; i < m.nv(); ++i) tau[i] = n(rng);
  DynamicsResult<double> result(m);
  constrained_forward_dynamics(state, result, tau, lambda, {.stabilize = false});
  MatX<double> K;
  VecX<double> k, e;
  loop_constraints(state, K, k, e);
  EXPECT_LT((K * state.v()).norm(), tol);
  EXPECT_LT((K * result.vdot + k).norm(), tol * (1 + k.norm()));
  mass_matrix_and_bias(state, result);
  EXPECT_LT((result.mass_matrix * result.vdot + result.bias + K.transpose() * lambda - tau).norm(),
            tol * (1 + tau.norm()));
}

TEST(LoopConstraints, FourBarClosesAndItsConstrainedDynamicsHold) {
  const Mechanism m = four_bar();
  ASSERT_EQ(num_loop_constraints(m), 5);
  MechanismState<double> state(m);
  VecX<double> q(3);
  q << 0.4, -0.9, -1.6;  // a rough guess near one assembly
  state.set_q(q);
  EXPECT_GT(loop_error(state), 0.1);  // the guess is really open
  EXPECT_LT(close_loops(state), 1e-9);
  EXPECT_LT(loop_error(state), 1e-9);
  std::mt19937 rng(3);
  expect_constrained_dynamics_hold(m, state, rng);
  // One degree of freedom: K has rank 2 in the plane (5 rows, 3 coordinates).
  MatX<double> K;
  VecX<double> k, e;
  loop_constraints(state, K, k, e);
  Eigen::JacobiSVD<MatX<double>> svd(K);
  EXPECT_EQ((svd.singularValues().array() > 1e-9).count(), 2);
}

TEST(LoopConstraints, StrandbeestClosesItsLoopsAndSatisfiesTheConstraints) {
  const Mechanism m = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/strandbeest/Strandbeest.urdf");
  EXPECT_EQ(m.loop_joints().size(), 42u);
  EXPECT_EQ(num_loop_constraints(m), 210);
  MechanismState<double> state(m);
  EXPECT_GT(loop_error(state), 1e-3);  // the zero configuration does not close the loops
  const double residual = close_loops(state, 1e-12, 200);
  EXPECT_LT(loop_error(state), 1e-9);
  EXPECT_LT(residual, 1e-9);
  std::mt19937 rng(5);
  expect_constrained_dynamics_hold(m, state, rng);
}

}  // namespace
}  // namespace robodyn

namespace robodyn {
namespace {

TEST(LoopConstraints, ALoopThatCannotCloseIsReported) {
  const Mechanism m = four_bar(0.3, 0.3);
  MechanismState<double> state(m);
  const LoopClosureReport report = close_loops_report(state, 1e-12, 200);
  EXPECT_FALSE(report.converged);
  EXPECT_GT(report.residual, 0.5);  // the gap is at least 2 − 1 − 0.3 − 0.3 = 0.4 m
  EXPECT_EQ(report.worst_loop_joint, "coupler_rocker");
}

// The paper's Strandbeest (Fig. 3): fixed joints kept as RigidBodyDynamics.jl's parse_urdf
// does and a floating base: 91 URDF joints + the floating joint, and 42 loop joints.
TEST(LoopConstraints, FloatingStrandbeestClosesAndSatisfiesTheConstraintsTo1e9) {
  const Mechanism m = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/strandbeest/Strandbeest.urdf",
                                          {.floating = true, .merge_fixed_joints = false});
  EXPECT_EQ(m.num_joints(), 92);
  EXPECT_EQ(m.loop_joints().size(), 42u);
  EXPECT_EQ(m.joint(0).type, JointType::floating);
  EXPECT_EQ(m.nv(), 73 + 6);
  MechanismState<double> state(m);
  const LoopClosureReport report = close_loops_report(state, 1e-12, 200);
  EXPECT_TRUE(report.converged);
  EXPECT_LT(report.residual, 1e-9);
  std::mt19937 rng(12);
  expect_constrained_dynamics_hold(m, state, rng, 1e-9);
  ConstrainedDynamicsWorkspace<double> w(m);
  DynamicsResult<double> result(m);
  const VecX<double> tau = VecX<double>::Zero(m.nv());
  constrained_forward_dynamics(state, result, tau, w, {.stabilize = false});
  EXPECT_LT((w.K * result.vdot + w.k).norm(), 1e-9);
  EXPECT_EQ(w.rank, m.nv() - 1 - 6);  // one crank degree of freedom and the free base
}

TEST(LoopConstraints, ConstrainedDynamicsAllocateNothingAfterConstruction) {
  for (const Mechanism& m : {four_bar(), mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) +
                                                             "/strandbeest/Strandbeest.urdf")}) {
    MechanismState<double> state(m);
    close_loops(state);
    ConstrainedDynamicsWorkspace<double> w(m);
    DynamicsResult<double> result(m);
    const VecX<double> tau = VecX<double>::Constant(m.nv(), 0.1);
    constrained_forward_dynamics(state, result, tau, w);  // warm (first use of the caches)
    state.invalidate();
    testing::AllocationCounter counter;
    constrained_forward_dynamics(state, result, tau, w);
    loop_constraints(state, w);
    EXPECT_EQ(counter.count(), 0u) << m.name();
  }
}

}  // namespace
}  // namespace robodyn
