// Atlas standing on flat ground (12 foot points, k = 500e3) under the PD hold of its nominal
// pose with the stance feed-forward: simulated seconds per wall second (the real-time factor)
// per integrator and step, one thread. Each iteration simulates ROBODYN_SIM_BENCH_SECONDS
// (default 2) seconds; the counters report the real-time factor, the CoM's largest deviation
// [mm] and the largest foot slip [mm] (a step is "stable" when both stay small).
// With the MuJoCo peer built, MuJoCo 2.2.2 simulates the same scene (mujoco_standing.h) in the
// same run, and a table of median real-time factors with the robodyn / MuJoCo ratios follows
// Google Benchmark's output (on stderr with --benchmark_format=json or csv).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <iostream>
#include <map>
#include <memory>

#ifdef ROBODYN_HAVE_MUJOCO_PEER
#include "mujoco_standing.h"
#endif

#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/sim.h"

namespace {

using namespace robodyn;

struct Scene {
  Mechanism m = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf", {.floating = true});
  SoftContact contact{m, contact_points_from_collisions(m), {HalfSpace::ground()}, atlas_contact_model()};
};

double cpu_seconds() {  // this thread's CPU time
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

Scene& scene() {
  static Scene s;
  return s;
}

void BM_AtlasStanding(benchmark::State& bench, IntegratorKind kind, double dt, int jacobian_reuse = 0,
                      bool rosenbrock_adaptive = false) {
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
  options.integrator_options.jacobian_reuse = jacobian_reuse;
  options.integrator_options.rosenbrock_adaptive = rosenbrock_adaptive;
  // Fixed steps: samples at a multiple of the step, so every step is a full dt. Adaptive ROS2
  // has no dense output: its samples cap its steps, hence every 50 ms.
  options.sample_interval = kind == IntegratorKind::dormand_prince ? 0.01 : rosenbrock_adaptive ? 0.05 : 10 * dt;
  double wall = 0, cpu = 0, simulated = 0, com_dev = 0, slip = 0, com_min = INFINITY, com_max = -INFINITY;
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
    const double cpu0 = cpu_seconds();
    const auto result = simulate<double>(state, duration, &pd, options);
    cpu += cpu_seconds() - cpu0;
    wall += result.wall_time;
    simulated += result.final_time;
    steps += result.steps;
    if (!result.ok() && ok) bench.SetLabel(result.message);
    ok &= result.ok();
    com_dev = std::max(com_dev, monitor.com_max_deviation());
    slip = std::max(slip, monitor.max_foot_slip());
    com_min = std::min(com_min, monitor.com_height_min());
    com_max = std::max(com_max, monitor.com_height_max());
  }
  bench.counters["com_min_m"] = com_min;
  bench.counters["com_max_m"] = com_max;
  bench.counters["real_time_factor"] = simulated / wall;
  bench.counters["cpu_real_time_factor"] = simulated / cpu;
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

// Stiff: ROS2 with the PD hold's ∂τ/∂x in its Jacobian; a fresh Jacobian every step (as
// before), or one kept for N steps (ROS2 is a W-method, so reuse keeps it second order).
BENCHMARK_CAPTURE(BM_AtlasStanding, ros2_1ms_jac1, IntegratorKind::rosenbrock2, 1e-3, 1)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_AtlasStanding, ros2_4ms_jac100, IntegratorKind::rosenbrock2, 4e-3, 100)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_AtlasStanding, ros2_8ms_jac100, IntegratorKind::rosenbrock2, 8e-3, 100)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_AtlasStanding, ros2_16ms_jac60, IntegratorKind::rosenbrock2, 16e-3, 60)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_AtlasStanding, ros2_25ms_jac40, IntegratorKind::rosenbrock2, 25e-3, 40)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_AtlasStanding, ros2_50ms_jac20, IntegratorKind::rosenbrock2, 50e-3, 20)->Unit(benchmark::kMillisecond)->Iterations(1);
// Adaptive ROS2 (tolerances 1e-4, first trial step 5 ms, a Jacobian per 20 accepted steps).
BENCHMARK_CAPTURE(BM_AtlasStanding, ros2_adaptive_tol1e-4, IntegratorKind::rosenbrock2, 5e-3, 20, true)->Unit(benchmark::kMillisecond)->Iterations(1);

#ifdef ROBODYN_HAVE_MUJOCO_PEER
bench::MujocoStanding& mujoco_scene() {
  static MechanismState<double> nominal = [] {
    MechanismState<double> s(scene().m);
    set_atlas_nominal_configuration(s);
    place_on_ground(s, scene().contact);
    return s;
  }();
  static bench::MujocoStanding mj(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf", nominal, scene().contact);
  return mj;
}

void BM_MujocoStanding(benchmark::State& bench, bench::MujocoIntegrator kind, double dt) {
  Scene& sc = scene();
  const char* env = std::getenv("ROBODYN_SIM_BENCH_SECONDS");
  const double duration = env ? std::atof(env) : 2.0;
  MechanismState<double> nominal(sc.m);
  set_atlas_nominal_configuration(nominal);
  place_on_ground(nominal, sc.contact);
  // robodyn's controller, gains and feed-forward, evaluated on MuJoCo's state.
  PdHoldController pd = make_pd_hold(nominal, &sc.contact);
  bench::MujocoStanding& mj = mujoco_scene();
  double wall = 0, cpu = 0, simulated = 0, com_min = INFINITY, com_max = -INFINITY, com_dev = 0;
  bool ok = true;
  for (auto _ : bench) {
    const bench::MujocoRun r = mj.run(kind, dt, duration, pd);
    wall += r.wall;
    cpu += r.cpu;
    simulated += r.simulated;
    com_min = std::min(com_min, r.com_min);
    com_max = std::max(com_max, r.com_max);
    com_dev = std::max(com_dev, r.com_deviation);
    ok &= r.finite;
  }
  bench.counters["real_time_factor"] = simulated / wall;
  bench.counters["cpu_real_time_factor"] = simulated / cpu;
  bench.counters["com_min_m"] = com_min;
  bench.counters["com_max_m"] = com_max;
  bench.counters["com_deviation_mm"] = 1e3 * com_dev;
  bench.counters["completed"] = ok ? 1 : 0;
}

BENCHMARK_CAPTURE(BM_MujocoStanding, euler_2ms, bench::MujocoIntegrator::euler, 2e-3)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_MujocoStanding, implicit_2ms, bench::MujocoIntegrator::implicit, 2e-3)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_MujocoStanding, rk4_2ms, bench::MujocoIntegrator::rk4, 2e-3)->Unit(benchmark::kMillisecond)->Iterations(1);
#endif

// Collects each run's real-time factor (the median aggregate with repetitions) for the table.
class TableReporter : public benchmark::BenchmarkReporter {
 public:
  explicit TableReporter(benchmark::BenchmarkReporter* display) : display_(display) {}
  bool ReportContext(const Context& context) override { return display_->ReportContext(context); }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      const bool aggregate = run.run_type == Run::RT_Aggregate;
      if (aggregate && run.aggregate_name != "median") continue;
      const auto it = run.counters.find("real_time_factor");
      if (it == run.counters.end()) continue;
      std::string name = run.run_name.function_name;
      if (!run.run_name.args.empty()) name += "/" + run.run_name.args;
      Entry& e = rows_[name];
      const double cpu = run.counters.at("cpu_real_time_factor").value;
      if (aggregate) e.median = it->second.value, e.cpu_median = cpu, e.have_median = true;
      else e.single = it->second.value, e.cpu_single = cpu;
      e.completed = run.counters.at("completed").value > 0.5;
      const auto com = run.counters.find("com_min_m");
      if (com != run.counters.end()) e.com_min = com->second.value, e.com_max = run.counters.at("com_max_m").value;
    }
    display_->ReportRuns(runs);
  }
  void Finalize() override { display_->Finalize(); }

  void print(std::ostream& out) const {
    double mj_euler = 0;
    for (const auto& [name, e] : rows_)
      if (name.find("Mujoco") != std::string::npos && name.find("euler_2ms") != std::string::npos) mj_euler = e.cpu();
    out << "\nAtlas standing on 12 foot points, median real-time factor: simulated s per wall s, and per CPU s\n"
           "of the simulating thread (what the ratio uses: the wall clock counts other processes too)\n";
    char line[240];
    std::snprintf(line, sizeof line, "%-40s %9s %9s %13s\n", "run", "wall", "CPU", "CPU ÷ MuJoCo Euler 2 ms");
    out << line;
    for (const auto& [name, e] : rows_) {
      char ratio[32] = "-";
      if (mj_euler > 0) std::snprintf(ratio, sizeof ratio, "%.2f", e.cpu() / mj_euler);
      std::snprintf(line, sizeof line, "%-40s %8.1fx %8.1fx %13s", name.c_str(), e.value(), e.cpu(), ratio);
      out << line;
      if (!e.completed) out << "   did not complete";
      if (e.com_min != 0) {
        std::snprintf(line, sizeof line, "   CoM height %.3f-%.3f m", e.com_min, e.com_max);
        out << line;
      }
      out << "\n";
    }
  }

 private:
  struct Entry {
    double single = 0, median = 0, cpu_single = 0, cpu_median = 0, com_min = 0, com_max = 0;
    bool have_median = false, completed = true;
    double value() const { return have_median ? median : single; }
    double cpu() const { return have_median ? cpu_median : cpu_single; }
  };
  std::unique_ptr<benchmark::BenchmarkReporter> display_;
  std::map<std::string, Entry> rows_;
};

}  // namespace

int main(int argc, char** argv) {
  std::string format = "console";
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], "--benchmark_format=", 19) == 0) format = argv[i] + 19;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  TableReporter reporter(benchmark::CreateDefaultDisplayReporter());
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  reporter.print(format == "console" ? std::cout : std::cerr);
  return 0;
}
