// The plant's effort limits (sim/effort_limits.h; tested with the LCM tests, whose forged
// commands they stop): a controller asking for 3000 N·m on every
// joint of Atlas gets each joint's URDF <limit effort> and no more; the run equals one whose
// controller asked for exactly the limits; the ratios and the saturated ticks are counted.
#include "robodyn/sim/effort_limits.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "robodyn/lcm/lcm.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/sim.h"
#include "models_dir.h"

namespace robodyn {
namespace {

// Atlas on flat ground in its nominal stance, as every Atlas test builds it.
struct AtlasScene {
  Mechanism mechanism =
      mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf", {.floating = true});
  SoftContact contact{mechanism, contact_points_from_collisions(mechanism), {HalfSpace::ground()},
                      atlas_contact_model()};
  MechanismState<double> state{mechanism};
  AtlasScene() {
    set_atlas_nominal_configuration(state);
    state.resize_s(contact.num_states());
    place_on_ground(state, contact);
  }
};

TEST(EffortLimits, AreTheUrdfsLimitsPerJoint) {
  AtlasScene scene;
  const Mechanism& m = scene.mechanism;
  const VecX<double> limits = effort_limits(m);
  // From models/atlas/atlas.urdf: <limit effort="890"> on the knees, none on the floating base.
  EXPECT_EQ(limits[m.joint(m.find_joint("l_leg_kny")).v_index], 890.0);
  EXPECT_EQ(limits[m.joint(m.find_joint("r_leg_kny")).v_index], 890.0);
  for (int i = 0; i < 6; ++i) EXPECT_TRUE(std::isinf(limits[i]));
  for (int i = 6; i < m.nv(); ++i)
    EXPECT_TRUE(limits[i] > 0 && std::isfinite(limits[i])) << m.v_names()[i];
}

TEST(EffortLimits, AForged3000NmCommandIsAppliedAtTheLimits) {
  AtlasScene scene;
  const Mechanism& m = scene.mechanism;
  const VecX<double> limits = effort_limits(m);
  FunctionController<double> forged([](double, MechanismState<double>&, VecX<double>& tau) {
    tau.setConstant(3000.0);
    tau.head<6>().setZero();
  });
  FunctionController<double> at_limits([&](double, MechanismState<double>&, VecX<double>& tau) {
    tau = limits;
    tau.head<6>().setZero();
  });
  PeriodicController<double> forged_300Hz(1.0 / 300.0, forged, m.nv()),
      limits_300Hz(1.0 / 300.0, at_limits, m.nv());
  SaturatingController plant(forged_300Hz, m), honest(limits_300Hz, m);
  VecX<double> tau(m.nv());
  tau.setZero();
  plant.tick(0.0, scene.state);
  plant.compute(0.0, scene.state, tau);
  for (int i = 6; i < m.nv(); ++i) EXPECT_EQ(tau[i], limits[i]) << m.v_names()[i];
  SimulationOptions<double> o;
  o.integrator = IntegratorKind::rk4;
  o.integrator_options.dt = 1.0 / 600.0;
  o.contact = &scene.contact;
  o.record = false;
  MechanismState<double> a = scene.state, b = scene.state;
  const auto ra = simulate(a, 0.02, &plant, o);
  const auto rb = simulate(b, 0.02, &honest, o);
  // Every joint at its limit throws the robot about: 20 ms (6 ticks) before it goes too fast.
  ASSERT_TRUE(ra.ok()) << ra.message;
  ASSERT_EQ(ra.controller_ticks, 6);
  EXPECT_EQ(a.q(), b.q());                 // the plant applied exactly the limits
  EXPECT_EQ(plant.saturated_ticks(), 7);  // 6 ticks of the run + the one above
  EXPECT_EQ(honest.saturated_ticks(), 0);
  EXPECT_DOUBLE_EQ(plant.max_effort_ratio(), 1.0);
  EXPECT_DOUBLE_EQ(honest.max_effort_ratio(), 1.0);
  EXPECT_DOUBLE_EQ(plant.max_requested_effort_ratio(), 3000.0 / limits.tail(m.nv() - 6).minCoeff());
  EXPECT_TRUE(rb.ok());
}

TEST(EffortLimits, MissingLimitsMeanUnlimited) {
  // The Acrobot's URDF has no <limit> elements: nothing saturates.
  const Mechanism m =
      mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/rbd_test_urdf/Acrobot.urdf");
  const VecX<double> limits = effort_limits(m);
  ASSERT_EQ(limits.size(), 2);
  EXPECT_TRUE(std::isinf(limits[0]) && std::isinf(limits[1]));
}

// Issue 22: kp = 1e300 in an LCM command is finite, and its law gives ±inf or NaN torques
// (1e300 · 1e300 · 0.1, inf − inf) that passed the effort limits (NaN compares false) and
// surfaced as a "diverged" run. The codec refuses such a command (a forged packet is rejected
// and counted, the previous command held); and should a law still overflow, the plant rejects
// the torque: status controller_failure naming the joint, the state before the step kept finite.
TEST(EffortLimits, AHugeFiniteLcmGainIsRejectedNotApplied) {
  AtlasScene scene;
  const Mechanism& m = scene.mechanism;
  const lcm::BotCoreCodec codec(m);
  bot_core::atlas_command_t msg;
  codec.init_command_message(msg);
  for (int i = 0; i < codec.num_joints(); ++i) {
    msg.position[i] = 1e300;  // the error e is 1e300 and kp · e overflows
    msg.k_q_p[i] = 1e300;
    msg.k_qd_p[i] = -1e300;
    msg.velocity[i] = 1e300;  // kp · e + kd · (v - qd): inf - inf = NaN
    msg.k_effort[i] = 255;
  }
  try {
    codec.check_command(msg);
    ADD_FAILURE() << "a command with kp = 1e300 was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("position[0] = "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
  }
  for (double& k : msg.k_q_p) k = 1e100;  // the largest accepted: the law stays finite
  for (double& x : msg.position) x = 1e100;
  for (double& k : msg.k_qd_p) k = -1e100;
  for (double& x : msg.velocity) x = 1e100;
  EXPECT_NO_THROW(codec.check_command(msg));
  {
    MechanismState<double> s = scene.state;
    VecX<double> tau(m.nv());
    codec.apply_command(msg, s, VecX<double>::Zero(m.nv()), 1.0 / 300.0, tau);
    EXPECT_TRUE(tau.allFinite());
  }
  for (int i = 0; i < codec.num_joints(); ++i) {  // back to the overflowing law, past the codec
    msg.position[i] = 1e300;
    msg.k_q_p[i] = 1e300;
    msg.k_qd_p[i] = -1e300;
    msg.velocity[i] = 1e300;
  }
  FunctionController<double> forged([&](double, MechanismState<double>& s, VecX<double>& tau) {
    codec.apply_command(msg, s, VecX<double>::Zero(m.nv()), 1.0 / 300.0, tau);
  });
  PeriodicController<double> at_300Hz(1.0 / 300.0, forged, m.nv());
  SaturatingController plant(at_300Hz, m);
  SimulationOptions<double> o;
  o.integrator = IntegratorKind::rk4;
  o.integrator_options.dt = 1.0 / 600.0;
  o.contact = &scene.contact;
  MechanismState<double> s = scene.state;
  const auto r = simulate(s, 0.1, &plant, o);
  EXPECT_EQ(r.status, SimulationStatus::controller_failure) << r.message;
  EXPECT_NE(r.message.find("non-finite torque on " + m.v_names()[6]), std::string::npos) << r.message;
  EXPECT_EQ(r.final_time, 0.0);
  EXPECT_TRUE(s.q().allFinite() && s.v().allFinite());
  EXPECT_EQ(plant.max_effort_ratio(), 0.0);  // nothing non-finite was counted as applied
}

// The same for a controller without effort limits (the Acrobot has none) and for each kind of
// non-finite value, through every integrator family: no limit to saturate at, still rejected.
TEST(EffortLimits, NonFiniteTorquesAreRejectedWithoutLimitsToo) {
  const Mechanism m = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/rbd_test_urdf/Acrobot.urdf");
  for (const double bad : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()}) {
    for (const IntegratorKind kind : {IntegratorKind::rk4, IntegratorKind::dormand_prince, IntegratorKind::rosenbrock2}) {
      FunctionController<double> broken([&](double t, MechanismState<double>&, VecX<double>& tau) {
        tau.setZero();
        if (t >= 0.05) tau[1] = bad;
      });
      SimulationOptions<double> o;
      o.integrator = kind;
      o.integrator_options.dt = 1e-3;
      MechanismState<double> s(m);
      s.set_q((VecX<double>(2) << 0.3, -0.2).finished());
      const auto r = simulate(s, 0.2, &broken, o);
      EXPECT_EQ(r.status, SimulationStatus::controller_failure) << bad << " " << r.message;
      EXPECT_NE(r.message.find("non-finite torque on " + m.v_names()[1]), std::string::npos) << r.message;
      // The run ends at the start of the step whose evaluation met the bad torque (an adaptive
      // step may have started well before 0.05 s).
      EXPECT_GT(r.final_time, 0.0);
      EXPECT_LE(r.final_time, 0.05);
      EXPECT_TRUE(s.q().allFinite() && s.v().allFinite());
    }
  }
}

// A huge but finite request is not rejected: it saturates at the limit, as before.
TEST(EffortLimits, AHugeFiniteTorqueSaturates) {
  AtlasScene scene;
  const Mechanism& m = scene.mechanism;
  FunctionController<double> huge([](double, MechanismState<double>&, VecX<double>& tau) {
    tau.setConstant(-1e300);
    tau.head<6>().setZero();
  });
  SaturatingController plant(huge, m);
  VecX<double> tau(m.nv());
  plant.compute(0.0, scene.state, tau);
  const VecX<double> limits = effort_limits(m);
  for (int i = 6; i < m.nv(); ++i) EXPECT_EQ(tau[i], -limits[i]) << m.v_names()[i];
  EXPECT_EQ(plant.max_effort_ratio(), 1.0);
  EXPECT_EQ(plant.saturated_ticks(), 1);
}

}  // namespace
}  // namespace robodyn
