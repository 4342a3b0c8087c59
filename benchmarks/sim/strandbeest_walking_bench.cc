// The Strandbeest walking on flat ground (the paper's Fig. 3; RigidBodySim reached 58 % of
// real time): floating base, 92 tree joints and 42 loop joints through the Baumgarte-
// stabilized constrained dynamics, soft contact on its 12 feet, the crank motor at 2 rad/s.
// Each iteration simulates 3 s with RK4; counters: real-time factor (wall) and distance walked [m].
#include <benchmark/benchmark.h>

#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/sim.h"

namespace {

using namespace robodyn;

void BM_StrandbeestWalking(benchmark::State& bench, double dt) {
  static const Mechanism m =
      mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/strandbeest/Strandbeest.urdf", {.floating = true});
  static const std::vector<ContactPoint> feet = strandbeest_feet(m);
  static const SoftContact ground(m, feet, {HalfSpace::ground()},
                                  {{.k = 500e3, .alpha = 0.2, .n = 1.5}, {.mu = 1.0, .k = 20e3, .b = 100.0}});
  MechanismState<double> start(m);
  set_strandbeest_start_configuration(start, feet);
  FunctionController<double> motor = strandbeest_crank_motor(m);
  SimulationOptions<double> options;
  options.integrator = IntegratorKind::rk4;
  options.integrator_options.dt = dt;
  options.contact = &ground;
  options.record = false;
  double wall = 0, simulated = 0, distance = 0;
  for (auto _ : bench) {
    MechanismState<double> state = start;
    const auto result = simulate(state, 3.0, &motor, options);
    if (!result.ok()) {
      bench.SkipWithError(result.message.c_str());
      return;
    }
    wall += result.wall_time;
    simulated += result.final_time;
    distance = (state.q().segment<2>(4) - start.q().segment<2>(4)).norm();
  }
  bench.counters["walking_real_time_factor"] = simulated / wall;  // not in the Atlas table
  bench.counters["distance_m"] = distance;
}
BENCHMARK_CAPTURE(BM_StrandbeestWalking, rk4_1ms, 1e-3)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_StrandbeestWalking, rk4_2_5ms, 2.5e-3)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
