// The batch runner's scaling (batch/batch_runner.h): Atlas push-recovery scenarios (QP
// controller at 300 Hz, RK4 at 1/600 s, ROBODYN_BATCH_BENCH_SECONDS simulated each, default 1)
// per wall second through run_batch with 1 and 2 worker threads, beside the peer that has no
// pool at all — the same scenarios one after the other on one ScenarioRunner, as a caller would
// loop without the batch API. The speed-up is what the pool gives; 1 worker against the loop is
// what the pool costs. Then the cost per task: zero-length scenarios (set-up, wrappers, one
// sample, result) through run_batch and through the loop; their difference is the pool's own
// overhead per scenario (threads, shared counter, per-call rig builds amortised). A table of the
// figures follows Google Benchmark's output (stderr with --benchmark_format=json or csv).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "robodyn/batch/batch.h"

namespace {

using namespace robodyn::batch;

constexpr int kScenarios = 16;  // a multiple of both worker counts: no idle tail
constexpr int kEmpty = 256;

double simulated_seconds() {
  const char* env = std::getenv("ROBODYN_BATCH_BENCH_SECONDS");
  return env ? std::atof(env) : 1.0;
}

// Pushes of 150 N spread over every horizontal direction, from 0.2 s for 0.1 s: scenarios of
// equal settings, so a worker builds its scene and controller once per run_batch call.
std::vector<Scenario> push_sweep(int n, double duration) {
  std::vector<Scenario> out(n);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    out[i].urdf = std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf";
    out[i].duration = duration;
    out[i].push.force = {150 * std::cos(a), 150 * std::sin(a), 0.0};
    out[i].push.start = 0.2;
  }
  return out;
}

std::map<std::string, double>& seconds_per_scenario() {  // the table's figures, per benchmark
  static std::map<std::string, double> m;
  return m;
}

void check(const std::vector<ScenarioResult>& results, benchmark::State& bench) {
  for (const ScenarioResult& r : results)
    if (!r.ok()) bench.SkipWithError(("a scenario failed: " + r.message).c_str());
}

void finish(benchmark::State& bench, const std::string& key, int scenarios, double wall) {
  const double per_iteration = wall / static_cast<double>(bench.iterations());
  bench.counters["scenarios_per_s"] = benchmark::Counter(scenarios / per_iteration);
  seconds_per_scenario()[key] = per_iteration / scenarios;
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void BM_RunBatch(benchmark::State& bench, bool empty) {
  const int workers = static_cast<int>(bench.range(0));
  const std::vector<Scenario> work = empty ? push_sweep(kEmpty, 0.0) : push_sweep(kScenarios, simulated_seconds());
  double wall = 0;
  for (auto _ : bench) {
    const double start = now();
    const std::vector<ScenarioResult> results = run_batch(work, {.workers = workers});
    wall += now() - start;
    check(results, bench);
  }
  finish(bench, std::string(empty ? "empty" : "push") + "/run_batch/" + std::to_string(workers),
         static_cast<int>(work.size()), wall);
}

// The peer: one runner, one scenario after the other, no threads. Its scene is built before
// the timing (as a caller's loop would build it once), so the difference to run_batch with one
// worker is the pool's whole cost, rig builds included.
void BM_RunnerLoop(benchmark::State& bench, bool empty) {
  const std::vector<Scenario> work = empty ? push_sweep(kEmpty, 0.0) : push_sweep(kScenarios, simulated_seconds());
  ScenarioRunner runner;
  runner.run(work.front());
  double wall = 0;
  for (auto _ : bench) {
    std::vector<ScenarioResult> results;
    results.reserve(work.size());
    const double start = now();
    for (const Scenario& s : work) results.push_back(runner.run(s));
    wall += now() - start;
    check(results, bench);
  }
  finish(bench, std::string(empty ? "empty" : "push") + "/loop", static_cast<int>(work.size()), wall);
}

BENCHMARK_CAPTURE(BM_RunnerLoop, push_sequential_peer, false)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_RunBatch, push, false)->Arg(1)->Arg(2)->ArgName("workers")->Unit(benchmark::kMillisecond)
    ->Iterations(3)->UseRealTime();
BENCHMARK_CAPTURE(BM_RunnerLoop, empty_sequential_peer, true)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_CAPTURE(BM_RunBatch, empty, true)->Arg(1)->Arg(2)->ArgName("workers")->Unit(benchmark::kMillisecond)
    ->Iterations(5)->UseRealTime();

void print_table(std::ostream& out) {
  auto& s = seconds_per_scenario();
  auto get = [&](const std::string& k) { return s.count(k) ? s.at(k) : NAN; };
  const double loop = get("push/loop"), one = get("push/run_batch/1"), two = get("push/run_batch/2");
  out << "\nbatch scaling: " << kScenarios << " Atlas push scenarios of " << simulated_seconds()
      << " s simulated (QP at 300 Hz, RK4 at 1/600 s)\n"
      << "  runner                         scenarios/s   vs loop   vs 1 worker\n";
  auto row = [&](const char* name, double sec) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-30s %11.2f %9.2f %13.2f\n", name, 1 / sec, loop / sec, one / sec);
    out << line;
  };
  row("one after the other (peer)", loop);
  row("run_batch, 1 worker", one);
  row("run_batch, 2 workers", two);
  const double empty_loop = get("empty/loop"), empty_one = get("empty/run_batch/1");
  char line[200];
  std::snprintf(line, sizeof line,
                "per task (%d zero-length scenarios): loop %.1f us, run_batch 1 worker %.1f us, 2 workers %.1f us; "
                "pool overhead %.1f us per scenario\n",
                kEmpty, 1e6 * empty_loop, 1e6 * empty_one, 1e6 * get("empty/run_batch/2"),
                1e6 * (empty_one - empty_loop));
  out << line;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  bool machine_readable = false;
  for (int i = 1; i < argc; ++i)
    if (std::strstr(argv[i], "--benchmark_format=json") || std::strstr(argv[i], "--benchmark_format=csv"))
      machine_readable = true;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  print_table(machine_readable ? std::cerr : std::cout);
  return 0;
}
