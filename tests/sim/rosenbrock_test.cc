// The stiff Rosenbrock method: its autodiff Jacobian matches finite differences, and on a
// stiffly damped contact it settles at a step where RK4 cannot.
#include <gtest/gtest.h>

#include <cmath>

#include "allocation_counter.h"
#include "robodyn/model/mechanism_builder.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/sim.h"
#include "models_dir.h"

namespace robodyn {
namespace {

TEST(Rosenbrock, AutodiffJacobianMatchesFiniteDifferences) {
  const Mechanism m = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/rbd_test_urdf/Acrobot.urdf");
  MechanismOde<double> ode(m, nullptr, nullptr);
  Rosenbrock2Integrator ros(ode, 1e-3);
  VecX<double> x(4), tau = VecX<double>::Zero(2);
  x << 0.4, -0.3, 1.0, 2.0;
  MatX<double> J(4, 4);
  ros.jacobian(0.0, x, tau, J);
  VecX<double> fp(4), fm(4);
  for (int j = 0; j < 4; ++j) {
    VecX<double> xp = x, xm = x;
    xp[j] += 1e-6;
    xm[j] -= 1e-6;
    ode.derivatives(0.0, xp, fp);
    ode.derivatives(0.0, xm, fm);
    // Central differences: truncation O(ε²)·|f'''| ~ 1e-11, rounding ~1e-16/ε·|f| ~ 1e-9.
    EXPECT_LT((J.col(j) - (fp - fm) / 2e-6).cwiseAbs().maxCoeff(), 1e-6) << j;
  }
}

TEST(Rosenbrock, SettlesAStifflyDampedContactWhereRk4CannotAndAllocatesNothing) {
  MechanismBuilder b("ball");
  const BodyId body = b.add_body("ball", SpatialInertia<double>::from_com(1.0, Vec3<double>::Zero(),
                                                                          Mat3<double>::Identity() * 4e-3));
  JointSpec j;
  j.name = "ball_to_world";
  j.type = JointType::floating;
  j.child = body;
  b.add_joint(j);
  const Mechanism ball = b.build();
  // α = 100: the contact's damping λ z^1.5 ≈ 1.5e3 N s/m on 1 kg, an eigenvalue near −1.5e3 /s:
  // explicit RK4 is stable only for h < 2.8/1.5e3 ≈ 1.9 ms.
  SoftContactModel model{{.k = 50e3, .alpha = 100.0, .n = 1.5}, {.mu = 0.5, .k = 1e3, .b = 50.0}};
  SoftContact contact(ball, {{"c", 1, Vec3<double>::Zero()}}, {HalfSpace::ground()}, model);
  const double z_static = std::pow(9.81 / 50e3, 1.0 / 1.5);
  auto final_speed = [&](IntegratorKind kind) {
    MechanismState<double> s(ball);
    s.mutable_q() << 1, 0, 0, 0, 0, 0, -z_static;
    s.mutable_v()[5] = -0.05;  // pushed down at 5 cm/s
    SimulationOptions<double> o;
    o.integrator = kind;
    o.integrator_options.dt = 5e-3;
    o.contact = &contact;
    // Overdamped: besides the fast mode, a slow one at K/c ≈ 4.4e3/1.5e3 ≈ 3 /s; 5 s → e^-15.
    const auto r = simulate<double>(s, 5.0, nullptr, o);
    return std::make_pair(r.ok() ? s.v().norm() : INFINITY, -s.q()[6]);
  };
  const auto [ros_speed, ros_z] = final_speed(IntegratorKind::rosenbrock2);
  const auto [rk_speed, rk_z] = final_speed(IntegratorKind::rk4);
  EXPECT_LT(ros_speed, 1e-6);                  // L-stable: the stiff mode is damped out
  EXPECT_NEAR(ros_z, z_static, 1e-6);          // second order at 5 ms on a resting ball
  EXPECT_GT(rk_speed, 1e-3);                   // RK4 at 5 ms rings, bounces or diverges

  MechanismOde<double> ode(ball, &contact, nullptr);
  Rosenbrock2Integrator ros(ode, 5e-3);
  VecX<double> x = VecX<double>::Zero(ode.nx());
  x[0] = 1;
  x[6] = -z_static;
  double t = ros.step(0.0, x, 1.0);
  testing::AllocationCounter counter;
  for (int i = 0; i < 3; ++i) t += ros.step(t, x, 1.0);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace robodyn
