// Loop joints in simulation: MechanismOde goes through the constrained dynamics. A planar
// four-bar swinging passively under gravity for 10 s keeps its loop closed with Baumgarte
// stabilization, and without it conserves energy to the integrator's accuracy (the drift
// falls by ~2⁴ when the RK4 step is halved); an evaluation allocates nothing; the Dual
// instantiation agrees with double and with its central differences.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>

#include "allocation_counter.h"
#include "four_bar_mechanism.h"
#include "robodyn/dynamics/loop_constraints.h"
#include "robodyn/dynamics/momentum.h"
#include "robodyn/model/mechanism_builder.h"
#include "robodyn/sim/sim.h"

namespace robodyn {
namespace {

Mechanism four_bar(double coupler_length = 2.0, double rocker_length = 1.5) {
  return testing::four_bar_mechanism(coupler_length, rocker_length);
}

// A closed configuration with crank speed 2 rad/s and the other speeds from K v = 0.
VecX<double> initial_state(const Mechanism& m) {
  MechanismState<double> state(m);
  VecX<double> q(3);
  q << 0.4, -0.9, -1.6;
  state.set_q(q);
  EXPECT_LT(close_loops(state), 1e-12);
  MatX<double> K;
  VecX<double> k, e;
  loop_constraints(state, K, k, e);
  Eigen::JacobiSVD<MatX<double>> svd(K, Eigen::ComputeFullV);
  VecX<double> v = svd.matrixV().col(2);  // the one-dimensional null space (rank 2)
  v *= 2.0 / v[0];
  VecX<double> x(m.nq() + m.nv());
  x << state.q(), v;
  return x;
}

struct SwingRun {
  double max_loop_error = 0, max_energy_drift = 0;
};

SwingRun swing(const Mechanism& m, bool stabilize, double dt, double duration) {
  MechanismOde<double> ode(m, nullptr, nullptr);
  ode.loop_options().stabilize = stabilize;
  auto integrator = make_integrator(IntegratorKind::rk4, ode, {.dt = dt});
  VecX<double> x = initial_state(m);
  ode.set_state(x);
  MechanismState<double>& s = ode.state();
  const double e0 = kinetic_energy(s) + gravitational_potential_energy(s);
  ConstrainedDynamicsWorkspace<double> w(m);
  SwingRun run;
  double t = 0;
  const long steps = std::lround(duration / dt);
  for (long i = 0; i < steps; ++i) {
    t += integrator->step(t, x, dt);
    ode.set_state(x);
    loop_constraints(s, w);
    run.max_loop_error = std::max(run.max_loop_error, w.e.norm());
    run.max_energy_drift =
        std::max(run.max_energy_drift, std::abs(kinetic_energy(s) + gravitational_potential_energy(s) - e0));
  }
  return run;
}

TEST(LoopSimulation, FourBarStaysClosedOverTenSecondsWithBaumgarte) {
  const Mechanism m = four_bar();
  const SwingRun run = swing(m, true, 1e-3, 10.0);
  RecordProperty("max_loop_error", ::testing::PrintToString(run.max_loop_error));
  EXPECT_LT(run.max_loop_error, 1e-9);  // measured 7.6e-11
}

TEST(LoopSimulation, FourBarConservesEnergyWithoutBaumgarteToIntegratorAccuracy) {
  const Mechanism m = four_bar();
  const SwingRun coarse = swing(m, false, 2e-3, 10.0), fine = swing(m, false, 1e-3, 10.0);
  RecordProperty("drift_2ms", ::testing::PrintToString(coarse.max_energy_drift));
  RecordProperty("drift_1ms", ::testing::PrintToString(fine.max_energy_drift));
  RecordProperty("loop_error_1ms", ::testing::PrintToString(fine.max_loop_error));
  EXPECT_LT(fine.max_energy_drift, 2e-7);                          // measured 3.3e-8 J (5.2e-7 at 2 ms)
  EXPECT_GT(coarse.max_energy_drift / fine.max_energy_drift, 8.0);  // ~16 for 4th order
  EXPECT_LT(fine.max_loop_error, 1e-5);  // unstabilized: drifts, but only at the integrator's error
}

TEST(LoopSimulation, EvaluationWithLoopJointsAllocatesNothing) {
  const Mechanism m = four_bar();
  MechanismOde<double> ode(m, nullptr, nullptr);
  ASSERT_NE(ode.loop_workspace(), nullptr);
  const VecX<double> x = initial_state(m);
  VecX<double> xdot(ode.nx());
  ode.derivatives(0.0, x, xdot);
  testing::AllocationCounter counter;
  ode.derivatives(0.0, x, xdot);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_LT((ode.loop_workspace()->K * xdot.tail(m.nv()) + ode.loop_workspace()->k_s).norm(), 1e-9);
}

// The Dual instantiation (Rosenbrock's Jacobian sweeps) gives the same values, and its
// tangents match central differences of the double evaluation (1e-6: differences at 1e-6
// steps of a smooth function with second derivatives ~10).
TEST(LoopSimulation, DualEvaluationMatchesDoubleAndItsDerivative) {
  const Mechanism m = four_bar();
  MechanismOde<double> ode(m, nullptr, nullptr);
  MechanismOde<Dual> ode_d(m, nullptr, nullptr);
  const VecX<double> x = initial_state(m);
  VecX<double> xdot(ode.nx()), plus(ode.nx()), minus(ode.nx());
  ode.derivatives(0.0, x, xdot);
  const int k = m.nq();  // seed the crank's velocity
  VecX<Dual> xd(ode.nx()), xdot_d(ode.nx());
  for (int i = 0; i < x.size(); ++i) xd[i] = Dual(x[i], i == k ? 1.0 : 0.0);
  ode_d.derivatives(0.0, xd, xdot_d);
  const double h = 1e-6;
  VecX<double> xp = x, xm = x;
  xp[k] += h;
  xm[k] -= h;
  ode.derivatives(0.0, xp, plus);
  ode.derivatives(0.0, xm, minus);
  for (int i = 0; i < ode.nx(); ++i) {
    EXPECT_NEAR(xdot_d[i].v, xdot[i], 1e-12 * (1 + std::abs(xdot[i])));
    EXPECT_NEAR(xdot_d[i].d, (plus[i] - minus[i]) / (2 * h), 1e-6 * (1 + std::abs(xdot_d[i].d)));
  }
}

}  // namespace
}  // namespace robodyn
