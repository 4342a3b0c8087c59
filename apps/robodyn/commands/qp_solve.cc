// `robodyn qp-solve FILE.qps [--json] [--method M]`: reads a QPS file and solves it (the
// active-set method on small strictly convex problems, the interior-point method on
// semi-definite, linear and large sparse ones; docs/qp.md), printing the status, objective,
// accuracy and solve time. Exit codes: 0 optimal; 1 error (unreadable or malformed file,
// invalid data, a non-convex Hessian, a size limit); 2 usage; 3 solved but not optimal
// (primal_infeasible, dual_infeasible, max_iterations, numerical_error).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "apps/robodyn/command_registry.h"
#include "robodyn/common/error.h"
#include "robodyn/qp/auto_solver.h"
#include "robodyn/qp/qps_reader.h"

namespace {
using namespace robodyn::qp;

struct QpSolveOptions {
  std::string file;
  bool json = false;
  std::string method = "auto";
  double regularization = 0.0;
  double tolerance = 1e-9;
  int max_iterations = 0;  // 0: the method's default
  int repeat = 1;
  long long max_n = 1000000;
  long long max_nonzeros = 50000000;
  int max_dense_n = 5000;
};

constexpr int kExitError = 1;
constexpr int kExitNotOptimal = 3;

[[noreturn]] void fail(const QpSolveOptions& o, const std::string& message) {
  if (o.json) std::cout << nlohmann::json{{"file", o.file}, {"status", "error"}, {"message", message}}.dump(2) << "\n";
  std::cerr << "robodyn: error: " << message << "\n";
  throw CLI::RuntimeError(kExitError);
}

AutoSolverOptions solver_options(const QpSolveOptions& o, int n) {
  AutoSolverOptions s;
  s.method = o.method == "active-set" ? QpMethod::kActiveSet
             : o.method == "interior-point" ? QpMethod::kInteriorPoint
                                            : QpMethod::kAuto;
  if (s.method == QpMethod::kActiveSet && n > o.max_dense_n) {
    fail(o, o.file + ": " + std::to_string(n) + " variables is more than --max-dense-n " +
                std::to_string(o.max_dense_n) + " for the dense active-set method (n^2 memory); use --method interior-point");
  }
  s.active_set.hessian_regularization = o.regularization;
  s.interior_point.tolerance = o.tolerance;
  if (o.max_iterations > 0) {
    s.active_set.max_iterations = o.max_iterations;
    s.interior_point.max_iterations = o.max_iterations;
  }
  return s;
}

int exit_code(QpStatus status) {
  switch (status) {
    case QpStatus::kOptimal: return 0;
    case QpStatus::kInfeasible:
    case QpStatus::kUnbounded:
    case QpStatus::kMaxIterations:
    case QpStatus::kNumericalError: return kExitNotOptimal;
    default: return kExitError;
  }
}

void print(const QpSolveOptions& o, const QpsProblem& problem, const QpSolution& solution,
           QpMethod method, double us) {
  const SparseQp& qp = problem.qp;
  const bool optimal = solution.status == QpStatus::kOptimal;
  const double objective = optimal ? problem.objective(solution.x) : solution.objective;
  const RelativeAccuracy accuracy = optimal ? relative_accuracy(qp, solution) : RelativeAccuracy{};
  const int m = qp.num_equalities() + qp.num_inequalities();
  if (o.json) {
    auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    nlohmann::json j{{"file", o.file},
                     {"name", problem.name},
                     {"status", std::string(to_string(solution.status))},
                     {"message", std::string(solution.message())},
                     {"method", std::string(to_string(method))},
                     {"objective", number(objective)},
                     {"iterations", solution.iterations},
                     {"solve_time_us", us},
                     {"n", qp.num_variables()},
                     {"m", m},
                     {"nonzeros", qp.nonzeros()}};
    if (optimal) {
      j["primal_residual"] = accuracy.primal_residual;
      j["dual_residual"] = accuracy.dual_residual;
      j["duality_gap"] = accuracy.duality_gap;
      j["x"] = std::vector<double>(solution.x.data(), solution.x.data() + solution.x.size());
    }
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("%s: %d variables, %d equalities, %d inequalities, %lld non-zeros\n",
              problem.name.empty() ? o.file.c_str() : problem.name.c_str(), qp.num_variables(),
              qp.num_equalities(), qp.num_inequalities(), qp.nonzeros());
  std::printf("status:      %s\n", std::string(to_string(solution.status)).c_str());
  std::printf("method:      %s\n", std::string(to_string(method)).c_str());
  if (!optimal) std::printf("message:     %s\n", solution.message().data());
  std::printf("objective:   %.12g\n", objective);
  std::printf("iterations:  %d\n", solution.iterations);
  std::printf("solve time:  %.1f us (median of %d solves)\n", us, o.repeat);
  if (optimal) {
    std::printf("accuracy:    primal %.1e, dual %.1e, gap %.1e (relative)\n",
                accuracy.primal_residual, accuracy.dual_residual, accuracy.duality_gap);
  }
}

void run_qp_solve(const QpSolveOptions& o) {
  if (!std::isfinite(o.regularization) || o.regularization < 0) {
    fail(o, "--regularization must be a finite number >= 0");
  }
  if (!(o.tolerance >= 1e-14 && o.tolerance <= 1e-2)) fail(o, "--tolerance must lie in [1e-14, 1e-2]");
  QpsProblem problem;
  try {
    problem = read_qps(o.file, {.max_variables = o.max_n, .max_nonzeros = o.max_nonzeros});
  } catch (const robodyn::Error& e) {
    fail(o, e.what());
  }
  const SparseQp& qp = problem.qp;
  AutoSolver solver(solver_options(o, qp.num_variables()));
  QpSolution solution;
  std::vector<double> times;
  for (int k = 0; k < o.repeat; ++k) {  // cold solves; the first one also pays for cold caches
    solver.forget_warm_start();
    const auto start = std::chrono::steady_clock::now();
    solver.solve(qp, solution);
    times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  print(o, problem, solution, solver.last_method(), times[times.size() / 2]);
  const int code = exit_code(solution.status);
  if (code != 0) {
    if (!o.json) std::cerr << "robodyn: qp-solve: " << solution.message() << "\n";
    throw CLI::RuntimeError(code);
  }
}

void setup_qp_solve(CLI::App& app) {
  auto* cmd = app.add_subcommand("qp-solve", "Solve a convex QP or LP read from a QPS/MPS file (exit 0 optimal, 1 error, 2 usage, 3 infeasible/unbounded/not converged)");
  static QpSolveOptions options;
  cmd->add_option("file", options.file, "QPS file (MPS with an optional QUADOBJ section)")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--json", options.json, "Print one JSON document (status, objective, primal_residual, dual_residual, duality_gap, iterations, solve_time_us, n, m)");
  cmd->add_option("--method", options.method, "auto (default), active-set or interior-point")
      ->check(CLI::IsMember({"auto", "active-set", "interior-point"}));
  cmd->add_option("--regularization", options.regularization,
                  "Active-set method only: add this to the Hessian's diagonal (changes the problem)");
  cmd->add_option("--tolerance", options.tolerance, "Interior-point relative tolerance (default 1e-9)");
  cmd->add_option("--max-iterations", options.max_iterations, "Iteration limit (default: the method's own)")
      ->check(CLI::Range(1, 100000000));
  cmd->add_option("--repeat", options.repeat, "Solve this many times (cold) and report the median time")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--max-n", options.max_n, "Refuse files with more variables (default 1e6)")->check(CLI::Range(1LL, 100000000LL));
  cmd->add_option("--max-nonzeros", options.max_nonzeros, "Refuse files with more matrix non-zeros (default 5e7)")
      ->check(CLI::Range(1LL, 2000000000LL));
  cmd->add_option("--max-dense-n", options.max_dense_n, "Largest n for --method active-set (dense, n^2 memory; default 5000)")
      ->check(CLI::Range(1, 100000));
  cmd->callback([] { run_qp_solve(options); });
}

const robodyn::cli::RegisterCommand reg{"qp-solve", &setup_qp_solve};

}  // namespace
