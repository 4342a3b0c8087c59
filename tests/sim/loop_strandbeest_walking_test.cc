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
#include "robodyn/sim/strandbeest.h"
#include "models_dir.h"

namespace robodyn {
namespace {

TEST(LoopSimulation, StrandbeestWalksOnFlatGround) {
  const Mechanism m = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/strandbeest/Strandbeest.urdf",
                                          {.floating = true});
  const std::vector<ContactPoint> feet = strandbeest_feet(m);
  ASSERT_EQ(feet.size(), 12u);
  const SoftContact ground(m, feet, {HalfSpace::ground()},
                           {{.k = 500e3, .alpha = 0.2, .n = 1.5}, {.mu = 1.0, .k = 20e3, .b = 100.0}});
  MechanismState<double> state(m);
  set_strandbeest_start_configuration(state, feet);
  const Vec3<double> start = state.q().segment<3>(4);
  FunctionController<double> motor = strandbeest_crank_motor(m);
  SimulationOptions<double> o;
  o.integrator = IntegratorKind::rk4;
  o.integrator_options.dt = 2.5e-3;  // the same walk as at 1 ms to 1e-5 m, 2.5× cheaper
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
