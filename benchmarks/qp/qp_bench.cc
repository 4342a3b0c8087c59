// robodyn-qp-bench: the Atlas-shaped balancing QP (atlas_like_qp.h: 84 variables, 39
// equalities, 48 two-sided bounds) re-solved at 3000 consecutive 2 ms steps, cold or warm,
// with or without presolve. Each benchmark iteration is one step; the manual time is the
// whole Problem::solve() (parameter evaluation + presolve + solver + expansion), and the
// counters give min / median / p99 in µs of that and of the solver call alone, iterations,
// active bounds and the worst KKT residual (checked ≤ 1e-9 at every step).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "atlas_like_qp.h"
#include "robodyn/qp/kkt.h"
#ifdef ROBODYN_QP_BENCH_IPOPT
#include "ipopt_qp.h"
#endif

namespace {
using namespace robodyn::qp;
using Clock = std::chrono::steady_clock;
// 3000 steps (6 s of control); ROBODYN_QP_BENCH_STEPS overrides it (e.g. for callgrind).
int steps_from_environment() {
  const char* v = std::getenv("ROBODYN_QP_BENCH_STEPS");
  return v ? std::max(1, std::atoi(v)) : 3000;
}
const int kSteps = steps_from_environment();
constexpr double kKktLimit = 1e-9;

// Forwards to the solver Problem uses by default (AutoSolver: Goldfarb–Idnani on this
// strictly convex QP) and records the duration of each call.
class TimedSolver final : public QpSolver {
 public:
  explicit TimedSolver(const GoldfarbIdnaniOptions& options) : solver_({.active_set = options}) {}
  void reserve(int n, int me, int mi) override { solver_.reserve(n, me, mi); }
  QpStatus solve(const DenseQp& qp, QpSolution& solution) override {
    const auto start = Clock::now();
    const QpStatus status = solver_.solve(qp, solution);
    last_us = std::chrono::duration<double, std::micro>(Clock::now() - start).count();
    return status;
  }
  void forget_warm_start() override { solver_.forget_warm_start(); }
  std::string_view name() const override { return "timed auto"; }
  double last_us = 0;

 private:
  AutoSolver solver_;
};

// CPU time of this thread, µs: unlike the wall clock it excludes time spent preempted,
// which dominates the tails on a shared, loaded machine.
double thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e6 * double(t.tv_sec) + 1e-3 * double(t.tv_nsec);
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5))];
}

struct Row {
  std::string name;
  double solver_min, solver_median, solver_p99, total_min, total_median, total_p99;
  double iterations_median, iterations_max, active_median, active_max, kkt;
  double cpu_min, cpu_median, cpu_p99;
};
std::vector<Row> g_rows;
struct Peer {
  bool ran = false;
  double min, median, p99, vdot_error;
  int steps;
} g_peer;

void atlas_qp(benchmark::State& state, const char* name, bool warm, bool presolve) {
  bench::AtlasLikeModel model(1);
  ProblemOptions options;
  options.presolve = presolve;
  options.solver.warm_start = warm;
  bench::AtlasLikeQp qp = bench::build_atlas_like_qp(model, options);
  auto timed_owner = std::make_unique<TimedSolver>(options.solver);
  TimedSolver* timed = timed_owner.get();
  qp.problem.set_solver(std::move(timed_owner));
  qp.problem.solve();  // first solve: the set-up pass
  std::vector<double> solver_us, total_us, cpu_us, iterations, active;
  cpu_us.reserve(kSteps);
  solver_us.reserve(kSteps), total_us.reserve(kSteps), iterations.reserve(kSteps), active.reserve(kSteps);
  double worst_kkt = 0;
  for (auto _ : state) {
    model.step();
    const double cpu_start = thread_cpu_us();
    const auto start = Clock::now();
    qp.problem.solve();
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - start).count();
    cpu_us.push_back(thread_cpu_us() - cpu_start);
    state.SetIterationTime(us * 1e-6);
    if (qp.problem.status() != QpStatus::kOptimal) {
      state.SkipWithError(std::string(qp.problem.message()).c_str());
      return;
    }
    const double kkt = kkt_residuals(qp.problem.qp(), qp.problem.solution()).max();
    worst_kkt = std::max(worst_kkt, kkt);
    total_us.push_back(us);
    solver_us.push_back(timed->last_us);
    iterations.push_back(qp.problem.iterations());
    const auto y = qp.problem.solution().var_dual.segment(qp.rho.start(), qp.rho.size());
    active.push_back(double((y.array() != 0.0).count()));
  }
  if (worst_kkt > kKktLimit) {
    state.SkipWithError(("KKT residual " + std::to_string(worst_kkt) + " > 1e-9").c_str());
    return;
  }
  Row row{name, percentile(solver_us, 0.0), percentile(solver_us, 0.5), percentile(solver_us, 0.99),
          percentile(total_us, 0.0), percentile(total_us, 0.5), percentile(total_us, 0.99),
          percentile(iterations, 0.5), percentile(iterations, 1.0), percentile(active, 0.5),
          percentile(active, 1.0), worst_kkt, percentile(cpu_us, 0.0), percentile(cpu_us, 0.5),
          percentile(cpu_us, 0.99)};
  state.counters["cpu_median_us"] = row.cpu_median;
  state.counters["solver_min_us"] = row.solver_min;
  state.counters["solver_median_us"] = row.solver_median;
  state.counters["solver_p99_us"] = row.solver_p99;
  state.counters["total_median_us"] = row.total_median;
  state.counters["total_p99_us"] = row.total_p99;
  state.counters["iter_median"] = row.iterations_median;
  state.counters["iter_max"] = row.iterations_max;
  state.counters["active_bounds_max"] = row.active_max;
  state.counters["max_kkt"] = row.kkt;
  g_rows.push_back(row);
}

BENCHMARK_CAPTURE(atlas_qp, cold_no_presolve, "cold_no_presolve", false, false)->Iterations(kSteps)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(atlas_qp, warm_no_presolve, "warm_no_presolve", true, false)->Iterations(kSteps)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(atlas_qp, cold_presolve, "cold_presolve", false, true)->Iterations(kSteps)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(atlas_qp, warm_presolve, "warm_presolve", true, true)->Iterations(kSteps)->UseManualTime()->Unit(benchmark::kMicrosecond);

#ifdef ROBODYN_QP_BENCH_IPOPT
// The peer: Ipopt (interior point, exact bounds, tol 1e-12) on the full QP of each step,
// 1/10 of the steps (it is two orders of magnitude slower). The error column is the largest
// |Δv̇| against robodyn's solution (ρ is not unique to 1e-6, see the Ipopt oracle test).
void ipopt_peer(benchmark::State& state) {
  bench::AtlasLikeModel model(1);
  bench::AtlasLikeQp qp = bench::build_atlas_like_qp(model);
  std::vector<double> us;
  double worst_error = 0;
  for (auto _ : state) {
    model.step();
    qp.problem.solve();
    const auto start = Clock::now();
    const auto nlp = testing::solve_with_ipopt(qp.problem.qp());
    const double t = std::chrono::duration<double, std::micro>(Clock::now() - start).count();
    state.SetIterationTime(t * 1e-6);
    if (nlp->status != Ipopt::SUCCESS) {
      state.SkipWithError("Ipopt did not converge");
      return;
    }
    us.push_back(t);
    worst_error = std::max(worst_error, (nlp->x.head(36) - qp.problem.value(qp.vdot)).lpNorm<Eigen::Infinity>());
  }
  const double median = percentile(us, 0.5);
  state.counters["median_us"] = median;
  state.counters["max_vdot_error"] = worst_error;
  g_peer = {true, percentile(us, 0.0), median, percentile(us, 0.99), worst_error, int(us.size())};
}
BENCHMARK(ipopt_peer)->Iterations(std::max(1, kSteps / 10))->UseManualTime()->Unit(benchmark::kMicrosecond);
#endif

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("\nAtlas-shaped QP, %d steps, µs per solve (solver call | whole Problem::solve)\n", kSteps);
  std::printf("| case | solver min | median | p99 | solve() min | median | p99 | solve() CPU min | median | p99 | iterations median/max | active bounds median/max | max KKT |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Row& r : g_rows) {
    std::printf("| %s | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.0f/%.0f | %.0f/%.0f | %.1e |\n",
                r.name.c_str(), r.solver_min, r.solver_median, r.solver_p99, r.total_min, r.total_median,
                r.total_p99, r.cpu_min, r.cpu_median, r.cpu_p99, r.iterations_median, r.iterations_max,
                r.active_median, r.active_max, r.kkt);
  }
  if (g_peer.ran) {
    std::printf("\nPeer: Ipopt on the full QP (84 variables), %d steps: min %.0f, median %.0f, p99 %.0f µs; "
                "max |Δv̇| against robodyn %.1e\n",
                g_peer.steps, g_peer.min, g_peer.median, g_peer.p99, g_peer.vdot_error);
  }
  return 0;
}
