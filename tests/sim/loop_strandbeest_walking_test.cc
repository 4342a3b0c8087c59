// The Strandbeest walking on flat ground (the paper's Fig. 3, StrandbeestRobot.jl's powered
// walking: floating base, soft contact on the 12 feet, crank PD τ = −10 (v − 2)) through
// simulate(), i.e. MechanismOde with the loop-constrained dynamics and Baumgarte
// stabilization. Checks: the run completes, the loops stay closed, the robot stays up and
// moves; the real-time factor is recorded (not asserted: timings on a shared machine).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "robodyn/dynamics/loop_constraints.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/sim.h"

namespace robodyn {
namespace {

TEST(LoopSimulation, StrandbeestWalksOnFlatGround) {
  const Mechanism m = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/strandbeest/Strandbeest.urdf",
                                          {.floating = true});
  std::vector<ContactPoint> feet;
  for (BodyId b = 1; b < m.num_bodies(); ++b)
    if (m.body(b).name.find("bars_g_h_i") != std::string::npos)
      feet.push_back({m.body(b).name, b, Vec3<double>(0, 0, 0.49)});  // StrandbeestRobot.jl's foot point
  ASSERT_EQ(feet.size(), 12u);
  const SoftContact ground(m, feet, {HalfSpace::ground()},
                           {{.k = 500e3, .alpha = 0.2, .n = 1.5}, {.mu = 1.0, .k = 20e3, .b = 100.0}});
  // Start at the middle of every joint's range, as StrandbeestRobot.jl does (from the zero
  // configuration the loops close in an assembly with legs folded upward), then close.
  MechanismState<double> state(m);
  VecX<double> q0 = state.q();
  for (const Joint& j : m.joints())
    if (j.nq == 1 && std::isfinite(j.limits.position_lower[0]) && std::isfinite(j.limits.position_upper[0]))
      q0[j.q_index] = 0.5 * (j.limits.position_lower[0] + j.limits.position_upper[0]);
  state.set_q(q0);
  ASSERT_LT(close_loops(state, 1e-12, 200), 1e-9);
  double z_min = std::numeric_limits<double>::infinity();
  for (const ContactPoint& f : feet) z_min = std::min(z_min, state.X_WB(f.body).transform_point(f.p_B).z());
  VecX<double> q = state.q();
  q[6] -= z_min;  // lowest foot on the ground
  state.set_q(q);
  const Vec3<double> start = q.segment<3>(4);
  const int crank = m.joint(m.find_joint("joint_crossbar_crank")).v_index;
  FunctionController<double> motor([crank](double, MechanismState<double>& s, VecX<double>& tau) {
    tau[crank] = -10.0 * (s.v()[crank] - 2.0);
  });
  SimulationOptions<double> o;
  o.integrator = IntegratorKind::rk4;
  o.integrator_options.dt = 1e-3;
  o.contact = &ground;
  o.sample_interval = 0.05;
  const double duration = 3.0;
  const auto r = simulate<double>(state, duration, &motor, o);
  ASSERT_TRUE(r.ok()) << r.message;
  RecordProperty("real_time_factor", ::testing::PrintToString(duration / r.wall_time));
  ConstrainedDynamicsWorkspace<double> w(m);
  double worst_loop_error = 0, lowest_base = 1e9, least_upright = 1;
  for (int i = 0; i < r.trajectory.size(); ++i) {
    state.set_q(r.trajectory.q[i]);
    state.set_v(r.trajectory.v[i]);
    loop_constraints(state, w);
    worst_loop_error = std::max(worst_loop_error, w.e.norm());
    lowest_base = std::min(lowest_base, r.trajectory.q[i][6]);
    least_upright = std::min(least_upright, state.X_WB(1).R(2, 2));  // the crossbar's z axis, up
  }
  RecordProperty("worst_loop_error", ::testing::PrintToString(worst_loop_error));
  RecordProperty("lowest_base", ::testing::PrintToString(lowest_base));
  RecordProperty("start_base", ::testing::PrintToString(start.z()));
  RecordProperty("least_upright", ::testing::PrintToString(least_upright));
  const Vec3<double> end = r.trajectory.q.back().segment<3>(4);
  RecordProperty("distance", ::testing::PrintToString((end - start).head<2>().norm()));
  EXPECT_LT(worst_loop_error, 1e-4);
  EXPECT_GT(lowest_base, start.z() - 0.1);              // stands on its legs
  EXPECT_GT(least_upright, 0.9);                         // upright
  EXPECT_GT((end - start).head<2>().norm(), 0.1);       // and walks
}

}  // namespace
}  // namespace robodyn
