// Atlas balancing under the QP standing controller (QPControl.jl's formulation):
//  - BM_StandingControllerStep: one control step — task and contact updates, the QP's
//    parameters, presolve, the warm-started solve and inverse dynamics — on states from a
//    balancing run with velocity noise (so the tasks and the active set move). Counters give
//    the per-step min / median / p99 / max in µs and the QP iterations.
//  - BM_BalanceClosedLoop: 2 s of balancing at 300 Hz (RK4) per iteration; the counter is the
//    real-time factor (simulated seconds per wall second), no LCM.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>

#include "robodyn/control/standing_controller.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/sim.h"

namespace {

using namespace robodyn;
using Clock = std::chrono::steady_clock;

struct Scene {
  Mechanism m = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf", {.floating = true});
  SoftContact contact{m, contact_points_from_collisions(m), {HalfSpace::ground()}, atlas_contact_model()};
  MechanismState<double> nominal{m};
  Scene() {
    set_atlas_nominal_configuration(nominal);
    nominal.resize_s(contact.num_states());
    place_on_ground(nominal, contact);
  }
};

Scene& scene() {
  static Scene s;
  return s;
}

double percentile(std::vector<double>& x, double p) {
  const auto k = static_cast<std::size_t>(p * (x.size() - 1));
  std::nth_element(x.begin(), x.begin() + k, x.end());
  return x[k];
}

void BM_StandingControllerStep(benchmark::State& bench) {
  Scene& sc = scene();
  MechanismState<double> state = sc.nominal;
  control::StandingController controller(sc.m, sc.contact.points(), state);
  // States along a balancing run, with velocity noise.
  std::vector<VecX<double>> qs, vs;
  {
    MechanismState<double> sim_state = sc.nominal;
    PeriodicController<double> periodic(1.0 / 300.0, controller, sc.m.nv());
    SimulationOptions<double> options;
    options.integrator = IntegratorKind::rk4;
    options.integrator_options.dt = 1.0 / 600.0;
    options.contact = &sc.contact;
    options.sample_interval = 1.0 / 300.0;
    const auto result = simulate(sim_state, 1.0, &periodic, options);
    std::mt19937 rng(1);
    std::normal_distribution<double> noise(0.0, 0.05);
    for (int k = 0; k < result.trajectory.size(); ++k) {
      qs.push_back(result.trajectory.q[k]);
      VecX<double> v = result.trajectory.v[k];
      for (int i = 0; i < v.size(); ++i) v[i] += noise(rng);
      vs.push_back(v);
    }
  }
  VecX<double> tau = VecX<double>::Zero(sc.m.nv());
  std::vector<double> times;
  times.reserve(1 << 20);
  long iterations = 0, k = 0;
  for (auto _ : bench) {
    state.set_q(qs[k]);
    state.set_v(vs[k]);
    k = (k + 1) % static_cast<long>(qs.size());
    const auto start = Clock::now();
    controller.compute(0.0, state, tau);
    times.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
    iterations += controller.momentum_controller().qp_iterations();
    benchmark::DoNotOptimize(tau.data());
  }
  if (controller.momentum_controller().fallbacks() > 0) bench.SkipWithError("the QP failed on some step");
  bench.counters["min_us"] = *std::min_element(times.begin(), times.end());
  bench.counters["median_us"] = percentile(times, 0.5);
  bench.counters["p99_us"] = percentile(times, 0.99);
  bench.counters["max_us"] = *std::max_element(times.begin(), times.end());
  bench.counters["qp_iterations"] = static_cast<double>(iterations) / static_cast<double>(times.size());
}
BENCHMARK(BM_StandingControllerStep)->Unit(benchmark::kMicrosecond);

void BM_BalanceClosedLoop(benchmark::State& bench, double dt) {
  Scene& sc = scene();
  double wall = 0, simulated = 0;
  for (auto _ : bench) {
    MechanismState<double> state = sc.nominal;
    control::StandingController controller(sc.m, sc.contact.points(), state);
    PeriodicController<double> periodic(1.0 / 300.0, controller, sc.m.nv());
    SimulationOptions<double> options;
    options.integrator = IntegratorKind::rk4;
    options.integrator_options.dt = dt;
    options.contact = &sc.contact;
    options.record = false;
    const auto result = simulate(state, 2.0, &periodic, options);
    if (!result.ok() || controller.momentum_controller().fallbacks() > 0) {
      bench.SkipWithError("balancing run failed");
      return;
    }
    wall += result.wall_time;
    simulated += result.final_time;
  }
  bench.counters["real_time_factor"] = simulated / wall;
}
BENCHMARK_CAPTURE(BM_BalanceClosedLoop, rk4_1_600s, 1.0 / 600.0)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_BalanceClosedLoop, rk4_1_300s, 1.0 / 300.0)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
