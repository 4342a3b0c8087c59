// `robodyn qp-solve FILE.qps [--json]`: reads a QPS file, solves it with the Goldfarb–Idnani
// solver and prints status, objective, iterations and solve time (a way to try the solver on
// one's own problems).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "apps/robodyn/command_registry.h"
#include "robodyn/qp/goldfarb_idnani.h"
#include "robodyn/qp/kkt.h"
#include "robodyn/qp/qps_reader.h"

namespace {

struct QpSolveOptions {
  std::string file;
  bool json = false;
  double regularization = 0.0;
  int max_iterations = 10000;
  int repeat = 11;
};

void run_qp_solve(const QpSolveOptions& o) {
  using namespace robodyn::qp;
  const QpsProblem problem = read_qps(o.file);
  const DenseQp& qp = problem.qp;
  GoldfarbIdnaniOptions options;
  options.hessian_regularization = o.regularization;
  options.max_iterations = o.max_iterations;
  GoldfarbIdnaniSolver solver(options);
  solver.reserve(qp.num_variables(), qp.num_equalities(), qp.num_inequalities());
  QpSolution solution;
  solution.resize(qp.num_variables(), qp.num_equalities(), qp.num_inequalities());
  // Median over cold solves (the first one also pays for cold caches).
  std::vector<double> times;
  for (int k = 0; k < o.repeat; ++k) {
    solver.forget_warm_start();
    const auto start = std::chrono::steady_clock::now();
    solver.solve(qp, solution);
    times.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  const double us = times[times.size() / 2];
  const bool optimal = solution.status == QpStatus::kOptimal;
  const double objective = optimal ? problem.objective(solution.x) : solution.objective;
  const int m = qp.num_equalities() + qp.num_inequalities();
  if (o.json) {
    nlohmann::json j{{"file", o.file},
                     {"name", problem.name},
                     {"status", std::string(to_string(solution.status))},
                     {"message", std::string(solution.message())},
                     {"objective", objective},
                     {"iterations", solution.iterations},
                     {"solve_time_us", us},
                     {"n", qp.num_variables()},
                     {"m", m}};
    if (optimal) {
      j["kkt_residual"] = kkt_residuals(qp, solution).max();
      j["x"] = std::vector<double>(solution.x.data(), solution.x.data() + solution.x.size());
    }
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("%s: %d variables, %d equalities, %d inequalities, %d bounded variables\n",
              problem.name.empty() ? o.file.c_str() : problem.name.c_str(), qp.num_variables(),
              qp.num_equalities(), qp.num_inequalities(),
              int((qp.var_lower.array() > -1e300).count() + (qp.var_upper.array() < 1e300).count()));
  std::printf("status:      %s\n", std::string(to_string(solution.status)).c_str());
  if (!optimal) std::printf("message:     %s\n", solution.message().data());
  if (solution.status == QpStatus::kNotConvex) {
    std::printf("hint:        a positive semi-definite problem solves with --regularization 1e-9\n");
  }
  std::printf("objective:   %.12g\n", objective);
  std::printf("iterations:  %d\n", solution.iterations);
  std::printf("solve time:  %.1f us (median of %d cold solves)\n", us, o.repeat);
  if (optimal) std::printf("KKT residual: %.2e\n", kkt_residuals(qp, solution).max());
}

void setup_qp_solve(CLI::App& app) {
  auto* cmd = app.add_subcommand("qp-solve", "Solve a convex QP read from a QPS file");
  static QpSolveOptions options;
  cmd->add_option("file", options.file, "QPS file (MPS with a QUADOBJ section)")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--json", options.json, "Print one JSON document (status, objective, iterations, solve_time_us, n, m)");
  cmd->add_option("--regularization", options.regularization,
                  "Add this to the Hessian's diagonal (for positive semi-definite problems)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-iterations", options.max_iterations, "Limit on active-set changes")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--repeat", options.repeat, "Solve this many times (cold) and report the median time")
      ->check(CLI::PositiveNumber);
  cmd->callback([] { run_qp_solve(options); });
}

const robodyn::cli::RegisterCommand reg{"qp-solve", &setup_qp_solve};

}  // namespace
