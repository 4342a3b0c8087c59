// The controller's torques are the ones its QP solution asks for: at every step of a
// closed-loop run (standing, a push, the recovery), the τ it returns, the v̇ and the contact
// wrenches of its QP satisfy the equations of motion
//     M(q) v̇ + c(q, v) = Sᵀ τ + Σ_b J_bᵀ w_b
// to 1e-8 (relative to the size of the terms). M and c come from the dynamics module's
// composite-rigid-body algorithm, the Jacobians from geometric_jacobian: neither is what the
// controller's inverse dynamics uses, so a τ that dropped the floating-base rows' mismatch, a
// wrench applied at the wrong point or a v̇ other than the QP's would show here.
#include <gtest/gtest.h>

#include "atlas_scene.h"
#include "robodyn/control/standing_controller.h"
#include "robodyn/dynamics/inverse_dynamics.h"
#include "robodyn/dynamics/jacobian.h"
#include "robodyn/sim/disturbance.h"
#include "robodyn/sim/sim.h"

namespace robodyn::control {
namespace {

using testing::AtlasScene;

// Wraps the standing controller and checks each of its steps against the dynamics.
class CheckedController : public Controller<double> {
 public:
  CheckedController(StandingController& inner, const Mechanism& m)
      : inner_(&inner), dynamics_(m), J_(Mat6X<double>::Zero(6, m.nv())) {}

  void compute(double t, MechanismState<double>& state, VecX<double>& tau) override {
    inner_->compute(t, state, tau);
    const MomentumBasedController& qp = inner_->momentum_controller();
    if (qp.outcome() != ControlOutcome::solved) {
      ++unsolved_;
      return;
    }
    mass_matrix_and_bias(state, dynamics_);
    const VecX<double>& vdot = qp.joint_accelerations();
    VecX<double> residual = dynamics_.mass_matrix * vdot + dynamics_.bias - tau;
    double scale = 1.0 + (dynamics_.mass_matrix * vdot).cwiseAbs().maxCoeff() + dynamics_.bias.cwiseAbs().maxCoeff() +
                   tau.cwiseAbs().maxCoeff();
    const Mechanism& m = state.mechanism();
    for (BodyId b = 1; b < m.num_bodies(); ++b) {
      const Force<double>& w = qp.body_wrench(b);
      if (w.ang.isZero(0) && w.lin.isZero(0)) continue;
      geometric_jacobian(state, b, 0, J_);
      Vec6<double> w6;
      w6 << w.ang, w.lin;
      const VecX<double> generalized = J_.transpose() * w6;
      residual -= generalized;
      scale += generalized.cwiseAbs().maxCoeff();
    }
    // The floating joint carries no actuator: Sᵀτ is zero on its rows.
    EXPECT_EQ(tau.head<6>().cwiseAbs().maxCoeff(), 0.0);
    worst_ = std::max(worst_, residual.cwiseAbs().maxCoeff() / scale);
    ++checked_;
  }
  double worst() const { return worst_; }
  long checked() const { return checked_; }
  long unsolved() const { return unsolved_; }

 private:
  StandingController* inner_;
  DynamicsResult<double> dynamics_;
  Mat6X<double> J_;
  double worst_ = 0.0;
  long checked_ = 0, unsolved_ = 0;
};

TEST(DynamicsConsistency, TorquesReproduceTheQpAccelerationsAndWrenchesEveryStep) {
  AtlasScene scene;
  StandingController standing(scene.mechanism, scene.contact.points(), scene.state);
  CheckedController checked(standing, scene.mechanism);
  PeriodicController<double> periodic(1.0 / 300.0, checked, scene.state.nv());
  // A push along a diagonal, so that every contact's wrench and the recovery's accelerations
  // are far from the quiet standing solution.
  PushDisturbance push(&periodic, {.body = scene.mechanism.find_body("pelvis"),
                                   .force = Vec3<double>(120.0, -90.0, 0.0),
                                   .start = 0.5,
                                   .duration = 0.1});
  SimulationOptions<double> options;
  options.integrator = IntegratorKind::rk4;
  options.integrator_options.dt = 1.0 / 600.0;
  options.contact = &scene.contact;
  options.record = false;
  const auto result = simulate(scene.state, 2.0, &push, options);
  ASSERT_TRUE(result.ok()) << result.message;
  EXPECT_EQ(checked.unsolved(), 0);
  EXPECT_EQ(checked.checked(), result.controller_ticks);
  EXPECT_GE(checked.checked(), 600);
  EXPECT_LT(checked.worst(), 1e-8);
  std::printf("worst relative residual of M v̇ + c − Sᵀτ − Σ Jᵀw over %ld steps: %.2e\n", checked.checked(),
              checked.worst());
}

}  // namespace
}  // namespace robodyn::control
