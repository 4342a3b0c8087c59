// robodyn-qp-suite-bench: the public test problems of tests/qp/public_suite_test.cc (netlib
// KB2, Maros–Mészáros QPTEST, CVXQP1–3 at N = 100 and 1000, Hock–Schittkowski 21/35/76),
// each solved by robodyn (AutoSolver) and by Ipopt (Debian's, the peer) in the same run.
// Prints per problem the status, |f − f*| and the median time of both, then the number
// solved (|f − f*| ≤ 1e-6·max(1, |f*|)) and the shifted geometric mean of the solve times
// (shift 1 ms; a failure counts as 100× the slowest time of the run).
//
//   robodyn-qp-suite-bench [google-benchmark options]
//   robodyn-qp-suite-bench --write-cvxqp VARIANT N FILE   writes CVXQP<VARIANT> of size N as QPS
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "cvxqp.h"
#include "robodyn/qp/auto_solver.h"
#include "robodyn/qp/qps_reader.h"
#ifdef ROBODYN_QP_BENCH_IPOPT
#include "ipopt_qp.h"
#endif

namespace {
using namespace robodyn::qp;
using Clock = std::chrono::steady_clock;

struct SuiteProblem {
  std::string name;
  SparseQp qp;
  double constant = 0, published = 0;
};

std::vector<SuiteProblem> load_suite() {
  const std::string data = ROBODYN_QP_SUITE_DATA;
  std::vector<SuiteProblem> out;
  auto file = [&](const std::string& name, const std::string& path, double published) {
    const QpsProblem p = read_qps(data + "/" + path);
    out.push_back({name, p.qp, p.objective_constant, published});
  };
  file("HS21", "hs21.qps", -99.96);
  file("HS35", "hs35.qps", 1.0 / 9.0);
  file("HS76", "hs76.qps", -103.0 / 22.0);
  file("QPTEST", "public/qptest.qps", 4.3718750e+00);
  file("KB2", "public/kb2.mps", -1.7499001299e+03);
  const double table[3][2] = {{1.1590718e+04, 1.0875116e+06}, {8.1209405e+03, 8.2015543e+05}, {1.1943432e+04, 1.3628287e+06}};
  for (int v = 1; v <= 3; ++v) {
    out.push_back({"CVXQP" + std::to_string(v) + "_S", robodyn::qp::testing::cvxqp(v, 100), 0.0, table[v - 1][0]});
    out.push_back({"CVXQP" + std::to_string(v) + "_M", robodyn::qp::testing::cvxqp(v, 1000), 0.0, table[v - 1][1]});
  }
  return out;
}

struct Result {
  bool solved = false;
  double error = NAN, median_ms = NAN;
};
std::map<std::string, std::map<std::string, Result>> g_results;  // solver → problem → result

bool close_to(double f, double published) {
  return std::abs(f - published) <= 1e-6 * std::max(1.0, std::abs(published));
}

void record(benchmark::State& state, const std::string& solver, const SuiteProblem& p, std::vector<double>& ms, double f) {
  std::sort(ms.begin(), ms.end());
  Result r;
  r.error = std::abs(f - p.published);
  r.solved = close_to(f, p.published);
  r.median_ms = ms.empty() ? NAN : ms[ms.size() / 2];
  g_results[solver][p.name] = r;
  state.counters["abs_error"] = r.error;
  state.counters["median_ms"] = r.median_ms;
  if (!r.solved) state.SkipWithError("not solved to the published optimum");
}

void robodyn_solve(benchmark::State& state, const SuiteProblem* p) {
  std::vector<double> ms;
  double f = NAN;
  for (auto _ : state) {
    AutoSolver solver;
    QpSolution s;
    const auto start = Clock::now();
    solver.solve(p->qp, s);
    const double t = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    state.SetIterationTime(t * 1e-3);
    ms.push_back(t);
    f = s.status == QpStatus::kOptimal ? s.objective + p->constant : NAN;
  }
  record(state, "robodyn", *p, ms, f);
}

#ifdef ROBODYN_QP_BENCH_IPOPT
void ipopt_solve(benchmark::State& state, const SuiteProblem* p) {
  const DenseQp dense = to_dense(p->qp);
  std::vector<double> ms;
  double f = NAN;
  for (auto _ : state) {
    const auto start = Clock::now();
    const auto result = robodyn::qp::testing::solve_with_ipopt(dense);
    const double t = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    state.SetIterationTime(t * 1e-3);
    ms.push_back(t);
    f = result->status == Ipopt::SUCCESS ? dense.objective(result->x) + p->constant : NAN;
  }
  record(state, "ipopt", *p, ms, f);
}
#endif

void print_summary() {
  double slowest = 0;
  for (const auto& [solver, rows] : g_results) {
    for (const auto& [name, r] : rows) {
      if (std::isfinite(r.median_ms)) slowest = std::max(slowest, r.median_ms);
    }
  }
  std::printf("\n%-12s", "problem");
  for (const auto& [solver, rows] : g_results) std::printf(" | %-10s ms  |f-f*|   ", solver.c_str());
  std::printf("\n");
  const auto& first = g_results.begin()->second;
  for (const auto& [name, unused] : first) {
    std::printf("%-12s", name.c_str());
    for (const auto& [solver, rows] : g_results) {
      const auto it = rows.find(name);
      if (it == rows.end()) {
        std::printf(" | %-26s", "-");
        continue;
      }
      std::printf(" | %s %9.3f  %8.1e", it->second.solved ? "ok  " : "FAIL", it->second.median_ms, it->second.error);
    }
    std::printf("\n");
  }
  constexpr double kShiftMs = 1.0;
  for (const auto& [solver, rows] : g_results) {
    int solved = 0;
    double log_sum = 0;
    for (const auto& [name, r] : rows) {
      const double t = r.solved ? r.median_ms : 100.0 * slowest;
      solved += r.solved ? 1 : 0;
      log_sum += std::log(t + kShiftMs);
    }
    const double sgm = std::exp(log_sum / double(rows.size())) - kShiftMs;
    std::printf("%-8s solved %d/%zu, shifted geometric mean %.3f ms (shift %.0f ms)\n", solver.c_str(), solved,
                rows.size(), sgm, kShiftMs);
  }
}
}  // namespace

int main(int argc, char** argv) {
  if (argc == 5 && std::strcmp(argv[1], "--write-cvxqp") == 0) {
    const int variant = std::atoi(argv[2]), n = std::atoi(argv[3]);
    write_qps(robodyn::qp::testing::cvxqp(variant, n), "CVXQP" + std::to_string(variant) + "_N" + argv[3], argv[4]);
    return 0;
  }
  static const std::vector<SuiteProblem> suite = load_suite();
  for (const SuiteProblem& p : suite) {
    benchmark::RegisterBenchmark(("robodyn/" + p.name).c_str(), robodyn_solve, &p)
        ->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(p.qp.num_variables() >= 1000 ? 3 : 21);
#ifdef ROBODYN_QP_BENCH_IPOPT
    benchmark::RegisterBenchmark(("ipopt/" + p.name).c_str(), ipopt_solve, &p)
        ->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(p.qp.num_variables() >= 1000 ? 1 : 5);
#endif
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  print_summary();
  benchmark::Shutdown();
  return 0;
}
