// Parameterized QPs, built once and re-solved many times (after Parametron.jl).
//
//   ProblemBuilder builder;                           // 1. describe the structure
//   Variable v = builder.add_variables(2, "v");
//   auto target = builder.add_vector_parameter(2, [&](auto out) { out = goal; });
//   builder.minimize(squared_norm(v - target));
//   builder.add_constraint(v >= 0.0);
//   Problem problem(std::move(builder));              // 2. freeze it (allocates here only)
//   for (;;) {                                        // 3. re-solve: no heap allocation
//     goal = ...;
//     problem.solve();
//     if (problem.status() == QpStatus::kOptimal) use(problem.value(v));
//   }
//
// At set-up the constraints are sorted into equality rows, two-sided general rows and
// native variable bounds (an expression that is one variable times a positive constant),
// and equality rows that fix single variables are marked for presolve (presolve.h). Each
// solve advances the parameters' clock (so each parameter's function runs at most once,
// and only if something needs it), rewrites the non-constant coefficient blocks and
// right-hand sides into preallocated matrices, presolves, and calls the solver (by default
// the AutoSolver: Goldfarb–Idnani warm-started from the previous active set, or the
// interior-point method for semi-definite and large problems).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "robodyn/qp/dense_qp.h"
#include "robodyn/qp/expression.h"
#include "robodyn/qp/auto_solver.h"
#include "robodyn/qp/goldfarb_idnani.h"
#include "robodyn/qp/presolve.h"
#include "robodyn/qp/qp_solver.h"

namespace robodyn::qp {

struct ProblemOptions {
  /// Substitute equality rows that fix single variables before solving.
  bool presolve = true;
  /// Options of the active-set solver (the strictly convex, warm-started path).
  GoldfarbIdnaniOptions solver;
  /// Which method solves (auto_solver.h). kAuto: the warm-started active-set method, and the
  /// interior-point method when H is only positive semi-definite (an LP, a least-squares
  /// term on a few variables) or the problem is large.
  QpMethod method = QpMethod::kAuto;
  /// Options of the interior-point method.
  InteriorPointOptions interior_point;
};

/// Names a constraint of a problem (returned by ProblemBuilder::add_constraint).
struct ConstraintId {
  int index = -1;
};

class ProblemBuilder {
 public:
  ProblemBuilder();

  /// A vector of n decision variables.
  Variable add_variables(int n, std::string name = "");
  /// One scalar decision variable.
  Variable add_variable(std::string name = "");

  /// A scalar parameter: `f()` is called at most once per solve, when first needed.
  Parameter<double> add_scalar_parameter(std::function<double()> f);
  /// A vector parameter of `rows` entries; `f(out)` writes them in place.
  Parameter<Eigen::VectorXd> add_vector_parameter(
      int rows, std::function<void(Eigen::Ref<Eigen::VectorXd>)> f);
  /// A rows×cols matrix parameter; `f(out)` writes it in place.
  Parameter<Eigen::MatrixXd> add_matrix_parameter(
      int rows, int cols, std::function<void(Eigen::Ref<Eigen::MatrixXd>)> f);

  /// Adds `lower ≤ expr ≤ upper`, `expr == rhs`, ... (see expression.h).
  ConstraintId add_constraint(const ConstraintSpec& constraint, std::string name = "");
  /// Adds `objective` to the function minimized (terms accumulate).
  void minimize(const QuadraticExpr& objective);

  int num_variables() const { return n_; }

 private:
  friend class Problem;
  void check(const AffineExpr& e, const std::string& what) const;
  std::shared_ptr<detail::Clock> clock_;
  int n_ = 0;
  std::vector<std::string> variable_names_;  // one per scalar variable
  std::vector<ConstraintSpec> constraints_;
  std::vector<std::string> constraint_names_;
  QuadraticExpr objective_;
};

class Problem {
 public:
  /// Freezes the structure of `builder`. Throws robodyn::Error for an empty or ill-sized
  /// problem.
  explicit Problem(ProblemBuilder builder, ProblemOptions options = {});
  Problem(Problem&&) noexcept;
  Problem& operator=(Problem&&) noexcept;
  ~Problem();

  /// Re-evaluates the parameters and solves. No heap allocation (after the first solve).
  /// The result is also available through the accessors below until the next solve.
  const QpSolution& solve();
  /// Only re-evaluates the parameters into qp() and solver_qp(), without solving.
  void update();

  QpStatus status() const { return solution_.status; }
  std::string_view message() const { return solution_.message(); }
  int iterations() const { return solution_.iterations; }
  /// The objective at the solution, constant terms included (NaN unless optimal).
  double objective_value() const;
  /// Values of `v` at the solution (NaN unless optimal).
  Eigen::VectorBlock<const Eigen::VectorXd> value(const Variable& v) const;
  /// Multipliers of a constraint's rows, in the sign convention of dense_qp.h: with
  /// L = f + Σ y_i·row_i, y_i ≥ 0 on an active upper bound, ≤ 0 on an active lower bound.
  Eigen::VectorBlock<const Eigen::VectorXd> dual(ConstraintId c) const;

  /// The full QP as last evaluated (all equality rows, fixing rows included) and its
  /// solution in that space; kkt_residuals(qp(), solution()) certifies a solve.
  const DenseQp& qp() const { return qp_; }
  const QpSolution& solution() const { return solution_; }
  /// The QP handed to the solver (after presolve).
  const DenseQp& solver_qp() const { return options_.presolve ? reduced_ : qp_; }
  int num_fixed_variables() const { return presolve_.fixed_variables(); }

  QpSolver& solver() { return *solver_; }
  /// Replaces the backend (it is reserved for this problem's size).
  void set_solver(std::unique_ptr<QpSolver> solver);

 private:
  struct CompiledConstraint;
  struct CompiledObjectiveTerm;
  void compile(ProblemBuilder& builder);
  void write_constraint(CompiledConstraint& c, std::uint64_t epoch);
  void accumulate(CompiledObjectiveTerm& t, Eigen::MatrixXd& hessian, Eigen::VectorXd& linear,
                  double& constant, std::uint64_t epoch);
  void fill_constraint_duals();

  ProblemOptions options_;
  std::shared_ptr<detail::Clock> clock_;
  std::vector<CompiledConstraint> constraints_;
  std::vector<CompiledObjectiveTerm> objective_terms_;
  double objective_constant_ = 0;
  double objective_constant_terms_ = 0;  // of the constant terms, computed once
  Eigen::MatrixXd constant_hessian_;
  Eigen::VectorXd constant_linear_;
  bool evaluated_once_ = false;

  DenseQp qp_;
  DenseQp reduced_;
  FixedVariablePresolve presolve_;
  QpSolution solution_;
  QpSolution reduced_solution_;
  std::unique_ptr<QpSolver> solver_;
  QpStatus presolve_status_ = QpStatus::kOptimal;
};

}  // namespace robodyn::qp
