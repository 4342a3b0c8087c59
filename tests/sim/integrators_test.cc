// Integrators without contact: energy conservation of random floating and pinned robots per
// method with drift bounds and 4th-order convergence, momentum conservation, Munthe-Kaas
// keeping quaternions unit where RK4 drifts, zero allocation per step, and the periodic
// controller ticking exactly once per period under the adaptive method.
#include <gtest/gtest.h>

#include <cmath>

#include "allocation_counter.h"
#include "robodyn/dynamics/momentum.h"
#include "robodyn/model/mechanism_builder.h"
#include "robodyn/model/random_mechanism.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/sim.h"
#include "models_dir.h"

namespace robodyn {
namespace {

Mechanism random_robot(bool floating) {
  std::vector<JointType> types;
  for (int i = 0; i < 6; ++i) types.push_back(i % 3 == 2 ? JointType::prismatic : JointType::revolute);
  return random_tree_mechanism(types, floating ? 11 : 12, floating);
}

double energy(MechanismState<double>& s) { return kinetic_energy(s) + gravitational_potential_energy(s); }

// Largest |E(t) − E(0)| over a run of `duration` seconds, sampled every step.
double max_energy_drift(const Mechanism& m, IntegratorKind kind, double dt, double duration) {
  MechanismState<double> state(m);
  std::mt19937 rng(3);
  set_random_state(state, rng);
  const double e0 = energy(state);
  double drift = 0;
  SimulationOptions<double> options;
  options.integrator = kind;
  options.integrator_options.dt = dt;
  options.integrator_options.abs_tol = options.integrator_options.rel_tol = 1e-10;
  options.sample_interval = 0.0;
  options.record = false;
  options.on_sample = [&](double, MechanismState<double>& s) {
    drift = std::max(drift, std::abs(energy(s) - e0));
    return true;
  };
  const auto result = simulate<double>(state, duration, nullptr, options);
  EXPECT_TRUE(result.ok()) << result.message;
  return drift;
}

class EnergyTest : public ::testing::TestWithParam<std::tuple<bool, IntegratorKind>> {};

TEST_P(EnergyTest, ConservedWithFourthOrderDrift) {
  const auto [floating, kind] = GetParam();
  const Mechanism m = random_robot(floating);
  const double duration = 1.0;
  if (kind == IntegratorKind::dormand_prince) {
    // Tolerance 1e-10 per step on q, v of size ~1: over ~10³ steps the energy (~10 J)
    // cannot drift more than ~10³ · 10 · 1e-10 = 1e-6 J.
    const double drift = max_energy_drift(m, kind, 1e-3, duration);
    RecordProperty("drift", ::testing::PrintToString(drift));
    EXPECT_LT(drift, 1e-6);
    return;
  }
  const double coarse = max_energy_drift(m, kind, 8e-3, duration);
  const double fine = max_energy_drift(m, kind, 4e-3, duration);
  // Fourth-order methods: halving the step divides the error by 2⁴ = 16; ask for 10 to leave
  // room for the higher-order terms at these step sizes.
  EXPECT_GT(coarse / fine, 10.0) << coarse << " " << fine;
  RecordProperty("drift_h4e-3", ::testing::PrintToString(fine));
  // Absolute bound: E ~ 10 J, (h ω)⁴ with ω ~ 10 rad/s and h = 4e-3 gives ~2e-6 relative per
  // unit time; 1e-4 J leaves a factor of 5 for the random robot's faster modes.
  EXPECT_LT(fine, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(
    Integrators, EnergyTest,
    ::testing::Combine(::testing::Bool(), ::testing::Values(IntegratorKind::rk4, IntegratorKind::munthe_kaas4,
                                                            IntegratorKind::dormand_prince)),
    [](const auto& info) {
      return std::string(std::get<0>(info.param) ? "floating_" : "pinned_") + integrator_name(std::get<1>(info.param));
    });

TEST(Momentum, HorizontalMomentumAndVerticalAngularMomentumConservedUnderGravity) {
  // Gravity's wrench about the world origin, (c × m g, m g), has no horizontal force and no
  // vertical torque, so h_x, h_y (linear) and L_z are constants of the free-floating motion.
  const Mechanism m = random_robot(true);
  MechanismState<double> state(m);
  std::mt19937 rng(5);
  set_random_state(state, rng);
  const Momentum<double> h0 = momentum(state);
  SimulationOptions<double> options;
  options.integrator_options.dt = 1e-3;
  options.record = false;
  const auto result = simulate<double>(state, 1.0, nullptr, options);
  ASSERT_TRUE(result.ok());
  const Momentum<double> h1 = momentum(state);
  // MK4 at 1e-3 conserves these to the truncation error ~1e-9 of momenta of order 1.
  EXPECT_NEAR(h1.lin.x(), h0.lin.x(), 1e-7);
  EXPECT_NEAR(h1.lin.y(), h0.lin.y(), 1e-7);
  EXPECT_NEAR(h1.ang.z(), h0.ang.z(), 1e-7);
  // … while the vertical momentum changes by m g t (the check that gravity acts).
  EXPECT_NEAR(h1.lin.z() - h0.lin.z(), m.total_mass() * -9.81 * 1.0, 1e-6);
}

// A single tumbling rigid body: asymmetric inertia, fast spin.
Mechanism tumbling_body() {
  MechanismBuilder b("tumbler");
  Mat3<double> I = Vec3<double>(0.1, 0.2, 0.3).asDiagonal();
  const BodyId body = b.add_body("body", SpatialInertia<double>::from_com(1.0, Vec3<double>::Zero(), I));
  JointSpec j;
  j.name = "body_to_world";
  j.type = JointType::floating;
  j.child = body;
  b.add_joint(j);
  b.set_gravity(Vec3<double>::Zero());
  return b.build();
}

double quaternion_norm_error_after(IntegratorKind kind, double duration) {
  const Mechanism m = tumbling_body();
  MechanismOde<double> ode(m, nullptr, nullptr);
  IntegratorOptions o;
  o.dt = 1e-3;
  auto integrator = make_integrator(kind, ode, o);
  VecX<double> x = VecX<double>::Zero(ode.nx());
  x[0] = 1;
  x.segment<3>(7) << 30, 50, 70;  // ω [rad/s], body frame
  double worst = 0, t = 0;
  while (t < duration - 1e-12) {
    t += integrator->step(t, x, duration - t);
    worst = std::max(worst, std::abs(x.head<4>().norm() - 1.0));
  }
  return worst;
}

TEST(MuntheKaas, KeepsQuaternionsUnitWhereRk4Drifts) {
  const double mk = quaternion_norm_error_after(IntegratorKind::munthe_kaas4, 10.0);
  const double rk = quaternion_norm_error_after(IntegratorKind::rk4, 10.0);
  // Unit quaternion products round at ~1e-16 per step; 10⁴ steps stay far below 1e-12.
  EXPECT_LT(mk, 1e-12);
  // RK4 on q̇ = ½ q ⊗ ω scales |q| by 1 − x⁶/144 + … per step (x = h|ω|/2 ≈ 0.043 here):
  // ~4e-11 per step, ~4e-7 over 10⁴ steps.
  EXPECT_GT(rk, 1e-9);
  EXPECT_GT(rk, 1e3 * mk);
}

TEST(Integrators, ZeroAllocationPerStepOnAtlasWithContactAndPeriodicControl) {
  const Mechanism m = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf", {.floating = true});
  SoftContact contact(m, contact_points_from_collisions(m), {HalfSpace::ground()}, atlas_contact_model());
  FunctionController<double> damping([](double, MechanismState<double>& s, VecX<double>& tau) { tau = -s.v(); });
  PeriodicController<double> periodic(1e-2, damping, m.nv());
  for (IntegratorKind kind : {IntegratorKind::rk4, IntegratorKind::munthe_kaas4, IntegratorKind::dormand_prince}) {
    MechanismOde<double> ode(m, &contact, &periodic);
    auto integrator = make_integrator(kind, ode, {.dt = 1e-4});
    VecX<double> x = VecX<double>::Zero(ode.nx());
    x[0] = 1;
    x[6] = 0.9;  // feet near the ground
    ode.set_state(x);
    periodic.tick(0.0, ode.state());
    double t = integrator->step(0.0, x, 1e-3);
    testing::AllocationCounter counter;
    for (int i = 0; i < 5; ++i) t += integrator->step(t, x, 1e-3);
    EXPECT_EQ(counter.count(), 0u) << integrator_name(kind);
  }
}

TEST(PeriodicController, TicksExactlyOncePerPeriodWithTheAdaptiveIntegrator) {
  const Mechanism m = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/rbd_test_urdf/Acrobot.urdf");
  std::vector<double> times;
  FunctionController<double> inner([&](double t, MechanismState<double>& s, VecX<double>& tau) {
    times.push_back(t);
    tau = -5.0 * s.q() - 1.0 * s.v();
  });
  const double period = 1.0 / 300.0;
  const int n = 300;
  PeriodicController<double> periodic(period, inner, m.nv());
  MechanismState<double> state(m);
  state.mutable_q() << 0.4, 0.5;
  SimulationOptions<double> options;
  options.integrator = IntegratorKind::dormand_prince;
  options.integrator_options.dt = 0.05;  // a first trial step far longer than the period
  options.integrator_options.max_step = 0.05;
  options.sample_interval = 0.0;
  const auto result = simulate<double>(state, n * period, &periodic, options);
  ASSERT_TRUE(result.ok()) << result.message;
  ASSERT_EQ(static_cast<int>(times.size()), n);
  EXPECT_EQ(periodic.num_ticks(), n);
  for (int k = 0; k < n; ++k) EXPECT_NEAR(times[k], k * period, 1e-12) << k;  // exact landing
  EXPECT_NEAR(result.final_time, n * period, 1e-12);
}

TEST(PeriodicController, MissedTickIsReported) {
  const Mechanism m = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/rbd_test_urdf/Acrobot.urdf");
  FunctionController<double> inner([](double, MechanismState<double>&, VecX<double>&) {});
  PeriodicController<double> periodic(1e-2, inner, m.nv());
  MechanismOde<double> ode(m, nullptr, &periodic);
  VecX<double> x = VecX<double>::Zero(ode.nx()), xdot(ode.nx());
  ode.set_state(x);
  periodic.tick(0.0, ode.state());
  EXPECT_TRUE(ode.derivatives(0.005, x, xdot));
  EXPECT_FALSE(ode.derivatives(0.02, x, xdot));  // past t_last + Δt without a tick
  EXPECT_TRUE(periodic.failed());
}

TEST(Simulate, DivergenceStopsWithAMessageAndKeepsTheTrajectory) {
  const Mechanism m = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/rbd_test_urdf/Acrobot.urdf");
  // A destabilizing feedback τ = +1e4 q makes the state grow without bound.
  FunctionController<double> bad([](double, MechanismState<double>& s, VecX<double>& tau) { tau = 1e4 * s.q(); });
  MechanismState<double> state(m);
  state.mutable_q() << 0.1, 0.0;
  SimulationOptions<double> options;
  options.integrator = IntegratorKind::rk4;
  options.integrator_options.dt = 1e-2;
  options.max_speed = 1e3;
  const auto result = simulate<double>(state, 10.0, &bad, options);
  EXPECT_EQ(result.status, SimulationStatus::diverged);
  EXPECT_NE(result.message.find("diverged at t = "), std::string::npos) << result.message;
  EXPECT_GT(result.trajectory.size(), 1);
  EXPECT_LT(result.final_time, 10.0);
  EXPECT_TRUE(state.v().allFinite());  // the last good state
  EXPECT_LE(state.v().cwiseAbs().maxCoeff(), 1e3);
}

TEST(Simulate, DualScalarMatchesDouble) {
  const Mechanism m = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/rbd_test_urdf/Acrobot.urdf");
  MechanismState<double> sd(m);
  MechanismState<Dual> sx(m);
  sd.mutable_q() << 0.4, 0.5;
  VecX<Dual> q0(2);
  q0 << Dual(0.4, 1.0), Dual(0.5, 0.0);  // derivative with respect to the initial shoulder angle
  sx.set_q(q0);
  SimulationOptions<double> od;
  SimulationOptions<Dual> ox;
  od.integrator_options.dt = ox.integrator_options.dt = 1e-3;
  simulate<double>(sd, 0.5, nullptr, od);
  simulate<Dual>(sx, 0.5, nullptr, ox);
  // Same operations on the value part: equal to rounding.
  EXPECT_NEAR(sx.q()[1].v, sd.q()[1], 1e-12);
  // The tangent is the sensitivity ∂q(T)/∂q₁(0); compare with a central difference
  // (error O(ε²) ≈ 1e-8 for ε = 1e-4 on a smooth 0.5 s trajectory).
  auto final_elbow = [&](double q1) {
    MechanismState<double> s(m);
    s.mutable_q() << q1, 0.5;
    simulate<double>(s, 0.5, nullptr, od);
    return s.q()[1];
  };
  const double fd = (final_elbow(0.4 + 1e-4) - final_elbow(0.4 - 1e-4)) / 2e-4;
  EXPECT_NEAR(sx.q()[1].d, fd, 1e-6);
}

}  // namespace
}  // namespace robodyn

namespace robodyn {
namespace {

TEST(DormandPrince, DenseOutputSamplesWithoutShorteningSteps) {
  const Mechanism m = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/rbd_test_urdf/Acrobot.urdf");
  MechanismState<double> adaptive(m), reference(m);
  adaptive.mutable_q() << 0.4, 0.5;
  reference.mutable_q() << 0.4, 0.5;
  SimulationOptions<double> o;
  o.integrator = IntegratorKind::dormand_prince;
  o.integrator_options.abs_tol = o.integrator_options.rel_tol = 1e-9;
  o.sample_interval = 1e-3;
  const auto a = simulate<double>(adaptive, 2.0, nullptr, o);
  SimulationOptions<double> r;  // Munthe-Kaas RK4 at 1e-4: error ~1e-12, a reference here
  r.integrator_options.dt = 1e-4;
  r.sample_interval = 1e-3;
  const auto b = simulate<double>(reference, 2.0, nullptr, r);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  EXPECT_LT(a.steps, a.trajectory.size() / 2);  // samples every 1 ms, steps far longer
  double worst = 0;
  for (int i = 0; i < a.trajectory.size(); ++i) {
    EXPECT_NEAR(a.trajectory.t[i], b.trajectory.t[i], 1e-12);
    worst = std::max(worst, (a.trajectory.q[i] - b.trajectory.q[i]).cwiseAbs().maxCoeff());
  }
  // Cubic Hermite interpolation errs by ≤ h⁴/384 · max|q⁽⁴⁾|: with steps of ~10 ms and
  // |q⁽⁴⁾| ≲ 1e4 rad/s⁴ on this swinging double pendulum that is ≲ 3e-7 rad, plus the
  // 1e-9-tolerance integration error accumulated over 2 s; 1e-5 rad bounds both.
  EXPECT_LT(worst, 1e-5);
  RecordProperty("worst_dense_error", ::testing::PrintToString(worst));
}

}  // namespace
}  // namespace robodyn

namespace robodyn {
namespace {

TEST(Momentum, AllSixComponentsConservedInZeroGravity) {
  // A floating body with a two-link arm (revolute about y, then x), no gravity: no external
  // wrench, so the whole spatial momentum about the world origin is constant.
  MechanismBuilder b("arm");
  b.set_gravity(Vec3<double>::Zero());
  const auto inertia = [](double m) {
    return SpatialInertia<double>::from_com(m, Vec3<double>(0.1, 0.0, 0.2), Vec3<double>(0.02, 0.03, 0.04).asDiagonal());
  };
  const BodyId base = b.add_body("base", inertia(3.0));
  const BodyId upper = b.add_body("upper", inertia(1.0));
  const BodyId lower = b.add_body("lower", inertia(0.5));
  JointSpec j;
  j.name = "base_to_world";
  j.type = JointType::floating;
  j.child = base;
  b.add_joint(j);
  j = JointSpec{};
  j.name = "shoulder";
  j.parent = base;
  j.child = upper;
  j.axis = Vec3<double>::UnitY();
  j.X_PJ.p = Vec3<double>(0.2, 0.1, 0.0);
  b.add_joint(j);
  j.name = "elbow";
  j.parent = upper;
  j.child = lower;
  j.axis = Vec3<double>::UnitX();
  j.X_PJ.p = Vec3<double>(0.0, 0.0, 0.4);
  b.add_joint(j);
  const Mechanism m = b.build();
  for (IntegratorKind kind : {IntegratorKind::rk4, IntegratorKind::munthe_kaas4, IntegratorKind::dormand_prince}) {
    MechanismState<double> state(m);
    std::mt19937 rng(9);
    set_random_state(state, rng);
    const Vec6<double> h0 = momentum(state).vector();
    SimulationOptions<double> o;
    o.integrator = kind;
    o.integrator_options.dt = 1e-3;
    o.integrator_options.abs_tol = o.integrator_options.rel_tol = 1e-10;
    o.record = false;
    ASSERT_TRUE(simulate<double>(state, 2.0, nullptr, o).ok());
    // Momenta of order 1 kg m/s; 4th-order truncation at 1e-3 s (and the 1e-10 tolerance)
    // leaves ~1e-10 per second — 1e-8 bounds 2 s with margin.
    EXPECT_LT((momentum(state).vector() - h0).cwiseAbs().maxCoeff(), 1e-8) << integrator_name(kind);
  }
}

}  // namespace
}  // namespace robodyn
