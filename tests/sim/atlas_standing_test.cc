// Atlas standing on flat ground on its 12 foot points (k = 500e3, μ = 0.8) under the PD hold
// of AtlasRobot.jl's nominal pose plus the stance feed-forward, 10 s with RK4 at 3 ms: the
// CoM stays within 2 cm of where it started and the feet slide less than 1 mm; the same PD
// without the feed-forward sags beyond those 2 cm.
#include <gtest/gtest.h>

#include "robodyn/dynamics/momentum.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/sim.h"
#include "models_dir.h"

namespace robodyn {
namespace {

struct AtlasScene {
  Mechanism m = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf", {.floating = true});
  SoftContact contact{m, contact_points_from_collisions(m), {HalfSpace::ground()}, atlas_contact_model()};
  MechanismState<double> nominal{m};
  AtlasScene() {
    EXPECT_EQ(set_atlas_nominal_configuration(nominal), 12);
    place_on_ground(nominal, contact);
  }
};

struct StandingRun {
  SimulationResult<double> result;
  double com_deviation, foot_slip;
};

StandingRun stand(AtlasScene& scene, PdHoldController& pd, double duration) {
  MechanismState<double> state = scene.nominal;
  state.resize_s(scene.contact.num_states());
  StandingMonitor monitor(state, &scene.contact);
  SimulationOptions<double> options;
  options.integrator = IntegratorKind::rk4;
  options.integrator_options.dt = 3e-3;  // the largest step that stands (4 ms slides)
  options.contact = &scene.contact;
  options.sample_interval = 0.03;  // a multiple of the step: every step is a full 3 ms
  options.on_sample = [&](double, MechanismState<double>& s) {
    monitor.update(s);
    return true;
  };
  StandingRun run{simulate<double>(state, duration, &pd, options), 0, 0};
  run.com_deviation = monitor.com_max_deviation();
  run.foot_slip = monitor.max_foot_slip();
  return run;
}

TEST(AtlasStanding, NominalPoseMatchesAtlasRobot) {
  AtlasScene scene;
  // AtlasRobot.jl: pelvis at 0.85 m puts the feet within 2 cm of the ground; after placing
  // the feet at their static penetration the pelvis is near 0.84–0.86 m and the CoM above 1 m.
  EXPECT_NEAR(scene.nominal.q()[6], 0.85, 0.02);
  EXPECT_GT(center_of_mass(scene.nominal).z(), 1.0);
}

TEST(AtlasStanding, PdHoldWithFeedForwardStandsTenSeconds) {
  AtlasScene scene;
  PdHoldController pd = make_pd_hold(scene.nominal, &scene.contact);
  const StandingRun run = stand(scene, pd, 10.0);
  ASSERT_TRUE(run.result.ok()) << run.result.message;
  EXPECT_NEAR(run.result.final_time, 10.0, 1e-9);
  EXPECT_LT(run.com_deviation, 0.02);  // the bounds
  EXPECT_LT(run.foot_slip, 1e-3);
}

TEST(AtlasStanding, FeedForwardBalancesTheFloatingBase) {
  AtlasScene scene;
  const VecX<double> tau = stance_feedforward_torque(scene.nominal, &scene.contact);
  EXPECT_TRUE(tau.head<6>().isZero());  // nothing acts on the unactuated floating joint
  // Knees carry most of the weight: ~175 kg · 9.81 m/s² / 2 over a lever of ~0.1–0.2 m.
  const Mechanism& m = scene.m;
  const double knee = tau[m.joint(m.find_joint("l_leg_kny")).v_index];
  EXPECT_LT(knee, -50.0);
  EXPECT_GT(knee, -400.0);
}

TEST(AtlasStanding, WithoutFeedForwardTheKneesSag) {
  AtlasScene scene;
  const PdHoldController with = make_pd_hold(scene.nominal, &scene.contact);
  PdHoldController without(scene.m, with.q_nominal(), VecX<double>::Zero(scene.m.nv()), with.kp(), with.kd());
  const StandingRun run = stand(scene, without, 10.0);
  // The same gains alone leave a steady-state error g/K_p in every joint: beyond the 2 cm
  // that the run with the feed-forward meets.
  EXPECT_GT(run.com_deviation, 0.02);
}

}  // namespace
}  // namespace robodyn
