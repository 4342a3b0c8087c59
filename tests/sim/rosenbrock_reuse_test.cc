// ROS2 with a reused Jacobian and the controller's ∂τ/∂x: still second order with a frozen J
// (a W-method), its J includes a continuous controller, and Atlas stands under the PD hold at
// 25 ms steps — which it cannot without the controller in J.
#include <gtest/gtest.h>

#include <cmath>

#include "allocation_counter.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/sim.h"
#include "models_dir.h"

namespace robodyn {
namespace {

Mechanism acrobot() { return mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/rbd_test_urdf/Acrobot.urdf"); }

// The Acrobot swinging 0.5 s from (0.4, −0.3, 1, 2) under a PD law.
VecX<double> swing(const Mechanism& m, IntegratorKind kind, double dt, int reuse, bool controller_jacobian = true,
                   double adaptive_tol = 0, long* rejected = nullptr) {
  FunctionController<double> pd([](double, MechanismState<double>& s, VecX<double>& tau) {
    tau = -20.0 * s.q() - 2.0 * s.v();
  });
  MechanismState<double> s(m);
  s.mutable_q() << 0.4, -0.3;
  s.mutable_v() << 1.0, 2.0;
  SimulationOptions<double> o;
  o.integrator = kind;
  o.integrator_options.dt = dt;
  o.integrator_options.jacobian_reuse = reuse;
  o.integrator_options.controller_jacobian = controller_jacobian;
  o.integrator_options.rosenbrock_adaptive = adaptive_tol > 0;
  o.integrator_options.abs_tol = o.integrator_options.rel_tol = adaptive_tol;
  o.sample_interval = 0;
  o.record = false;
  const auto r = simulate<double>(s, 0.5, &pd, o);
  EXPECT_TRUE(r.ok()) << r.message;
  if (rejected) *rejected = r.rejected_steps;
  VecX<double> x(4);
  x << s.q(), s.v();
  return x;
}

TEST(RosenbrockReuse, SecondOrderEvenWithAFrozenJacobian) {
  const Mechanism m = acrobot();
  const VecX<double> reference = swing(m, IntegratorKind::rk4, 1e-5, 0);
  // Second order: halving h divides the error by ≈ 4 (first order would give 2). Measured
  // ratios: J without the controller, fresh every step 3.9–4.0; J with it frozen at t = 0,
  // 4.4–5.2. (A fresh J with the controller gives smaller errors at 10 ms but ratios of only
  // 2.7–3.3 over these steps, rising to 3.9 by 0.16 ms: not yet asymptotic here.)
  struct Case { int reuse; bool controller_jacobian; };
  for (const Case c : {Case{1, false}, Case{100000, true}, Case{100000, false}}) {
    auto error = [&](double h) {
      return (swing(m, IntegratorKind::rosenbrock2, h, c.reuse, c.controller_jacobian) - reference).norm();
    };
    const double e1 = error(1e-2), e2 = error(5e-3), e3 = error(2.5e-3);
    EXPECT_GT(e1 / e2, 3.5) << c.reuse << " " << c.controller_jacobian << ": " << e1 << " " << e2;
    EXPECT_GT(e2 / e3, 3.5) << c.reuse << " " << c.controller_jacobian << ": " << e2 << " " << e3;
    EXPECT_LT(e3, 2e-3) << c.reuse;
  }
}

TEST(RosenbrockReuse, AdaptiveStepsFollowTheTolerance) {
  const Mechanism m = acrobot();
  const VecX<double> reference = swing(m, IntegratorKind::rk4, 1e-5, 0);
  long rejected = 0;
  // A first trial step of 0.2 s (far too long) must be cut down by rejections.
  const double e4 = (swing(m, IntegratorKind::rosenbrock2, 0.2, 10, true, 1e-4, &rejected) - reference).norm();
  EXPECT_GT(rejected, 0);
  const double e6 = (swing(m, IntegratorKind::rosenbrock2, 0.2, 10, true, 1e-6) - reference).norm();
  const double e8 = (swing(m, IntegratorKind::rosenbrock2, 0.2, 10, true, 1e-8) - reference).norm();
  // The local error is controlled, the global one follows roughly in proportion (measured:
  // 1.3e-4 at 1e-4 with 5 rejections, ~1e-6 at 1e-6).
  EXPECT_LT(e4, 1e-2);
  EXPECT_LT(e6, e4 / 10) << e4 << " " << e6;
  EXPECT_LT(e8, e6 / 10) << e6 << " " << e8;
}

TEST(RosenbrockReuse, JacobianIncludesAContinuousController) {
  const Mechanism m = acrobot();
  FunctionController<double> pd([](double, MechanismState<double>& s, VecX<double>& tau) {
    tau = -50.0 * s.q() - 5.0 * s.v();
  });
  MechanismOde<double> ode(m, nullptr, &pd);
  Rosenbrock2Integrator ros(ode, 1e-3);
  VecX<double> x(4);
  x << 0.4, -0.3, 1.0, 2.0;
  const VecX<double> x0 = x;
  ASSERT_GT(ros.step(0.0, x, 1.0), 0.0);
  const MatX<double>& J = ros.last_jacobian();
  VecX<double> fp(4), fm(4);
  for (int j = 0; j < 4; ++j) {
    VecX<double> xp = x0, xm = x0;
    xp[j] += 1e-6;
    xm[j] -= 1e-6;
    ode.derivatives(0.0, xp, fp);
    ode.derivatives(0.0, xm, fm);
    // Central differences of the closed loop; the controller's part of J is a forward
    // difference of a linear law (exact up to rounding, ~1e-7 relative to gains of 50).
    EXPECT_LT((J.col(j) - (fp - fm) / 2e-6).cwiseAbs().maxCoeff(), 1e-5) << j;
  }
  // A fresh J (controller differences included) every step, still without allocation.
  ros.set_jacobian_reuse(1);
  double t = 1e-3;
  testing::AllocationCounter counter;
  for (int i = 0; i < 3; ++i) t += ros.step(t, x, 1.0);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(ros.jacobian_evaluations(), 4);
}

struct Standing {
  SimulationResult<double> result;
  double com_deviation, foot_slip;
};

Standing stand_ros2(double dt, int reuse, bool controller_jacobian, bool adaptive = false) {
  static const Mechanism m = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf", {.floating = true});
  static const SoftContact contact(m, contact_points_from_collisions(m), {HalfSpace::ground()}, atlas_contact_model());
  MechanismState<double> state(m);
  set_atlas_nominal_configuration(state);
  place_on_ground(state, contact);
  PdHoldController pd = make_pd_hold(state, &contact);
  state.resize_s(contact.num_states());
  StandingMonitor monitor(state, &contact);
  SimulationOptions<double> o;
  o.integrator = IntegratorKind::rosenbrock2;
  o.integrator_options.dt = dt;
  o.integrator_options.jacobian_reuse = reuse;
  o.integrator_options.controller_jacobian = controller_jacobian;
  o.integrator_options.rosenbrock_adaptive = adaptive;
  o.integrator_options.abs_tol = o.integrator_options.rel_tol = 1e-4;
  o.contact = &contact;
  o.sample_interval = adaptive ? 0.05 : dt;
  o.on_sample = [&](double, MechanismState<double>& s) {
    monitor.update(s);
    return true;
  };
  Standing out{simulate<double>(state, 10.0, &pd, o), 0, 0};
  out.com_deviation = monitor.com_max_deviation();
  out.foot_slip = monitor.max_foot_slip();
  return out;
}

TEST(RosenbrockReuse, AtlasStandsAt25msWithTheControllerInTheJacobian) {
  const Standing with = stand_ros2(25e-3, 40, true);  // one Jacobian per simulated second
  ASSERT_TRUE(with.result.ok()) << with.result.message;
  EXPECT_LT(with.com_deviation, 0.02);
  EXPECT_LT(with.foot_slip, 1e-3);
  // The PD hold explicit over a 25 ms step (its light links' modes reach 450 /s): it falls apart.
  const Standing without = stand_ros2(25e-3, 40, false);
  EXPECT_TRUE(!without.result.ok() || without.com_deviation > 0.02) << without.com_deviation;
  // Adaptive at tolerances 1e-4 from a 5 ms first step.
  const Standing adaptive = stand_ros2(5e-3, 20, true, true);
  ASSERT_TRUE(adaptive.result.ok()) << adaptive.result.message;
  EXPECT_LT(adaptive.com_deviation, 0.02);
  EXPECT_LT(adaptive.foot_slip, 1e-3);
}

}  // namespace
}  // namespace robodyn
