// Atlas standing on flat ground (12 foot points, k = 500e3) under the PD hold of its nominal
// pose with the stance feed-forward: simulated seconds per wall second (the real-time factor)
// per integrator and step, one thread. Each iteration simulates ROBODYN_SIM_BENCH_SECONDS
// (default 2) seconds; the counters report the real-time factor, the CoM's largest deviation
// [mm] and the largest foot slip [mm] (a step is "stable" when both stay small).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>

#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/sim.h"

namespace {

using namespace robodyn;

struct Scene {
  Mechanism m = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf", {.floating = true});
  SoftContact contact{m, contact_points_from_collisions(m), {HalfSpace::ground()}, atlas_contact_model()};
};

Scene& scene() {
  static Scene s;
  return s;
}

void BM_AtlasStanding(benchmark::State& bench, IntegratorKind kind, double dt) {
  Scene& sc = scene();
  const char* env = std::getenv("ROBODYN_SIM_BENCH_SECONDS");
  const double duration = env ? std::atof(env) : 2.0;
  MechanismState<double> nominal(sc.m);
  set_atlas_nominal_configuration(nominal);
  place_on_ground(nominal, sc.contact);
  PdHoldController pd = make_pd_hold(nominal, &sc.contact);
  SimulationOptions<double> options;
  options.integrator = kind;
  options.integrator_options.dt = dt;
  options.integrator_options.abs_tol = options.integrator_options.rel_tol = 1e-4;
  options.contact = &sc.contact;
  // Fixed steps: samples at a multiple of the step, so every step is a full dt.
  options.sample_interval = kind == IntegratorKind::dormand_prince ? 0.01 : 10 * dt;
  double wall = 0, simulated = 0, com_dev = 0, slip = 0;
  long steps = 0;
  bool ok = true;
  for (auto _ : bench) {
    MechanismState<double> state = nominal;
    state.resize_s(sc.contact.num_states());
    StandingMonitor monitor(state, &sc.contact);
    options.on_sample = [&](double, MechanismState<double>& s) {
      monitor.update(s);
      return true;
    };
    const auto result = simulate<double>(state, duration, &pd, options);
    wall += result.wall_time;
    simulated += result.final_time;
    steps += result.steps;
    if (!result.ok() && ok) bench.SetLabel(result.message);
    ok &= result.ok();
    com_dev = std::max(com_dev, monitor.com_max_deviation());
    slip = std::max(slip, monitor.max_foot_slip());
  }
  bench.counters["real_time_factor"] = simulated / wall;
  bench.counters["com_deviation_mm"] = 1e3 * com_dev;
  bench.counters["foot_slip_mm"] = 1e3 * slip;
  bench.counters["steps_per_s"] = steps / simulated;
  bench.counters["completed"] = ok ? 1 : 0;
}

BENCHMARK_CAPTURE(BM_AtlasStanding, rk4_2ms, IntegratorKind::rk4, 2e-3)->Unit(benchmark::kMillisecond)->Iterations(1);
// 3 ms is the largest RK4 step that stands (at 4 ms the feet slide and the CoM drops ~5 cm).
BENCHMARK_CAPTURE(BM_AtlasStanding, rk4_3ms, IntegratorKind::rk4, 3e-3)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_AtlasStanding, rk4_4ms, IntegratorKind::rk4, 4e-3)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_AtlasStanding, mk4_3ms, IntegratorKind::munthe_kaas4, 3e-3)->Unit(benchmark::kMillisecond)->Iterations(1);
// Adaptive: tolerances 1e-4 (abs and rel), first trial step 1 ms, samples every 10 ms.
BENCHMARK_CAPTURE(BM_AtlasStanding, dopri5_tol1e-4, IntegratorKind::dormand_prince, 1e-3)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
