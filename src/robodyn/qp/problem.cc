#include "robodyn/qp/problem.h"

#include <algorithm>
#include <limits>
#include <string>

#include "robodyn/common/error.h"

namespace robodyn::qp {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
using detail::Node;

// Columns [start, start + size) of x, stored at [local, local + size) of a compact block.
struct Range {
  int start, size, local;
};

// An affine expression prepared for writing its coefficients into rows of a matrix.
struct CompiledAffine {
  int rows = 0;
  std::vector<AffineExpr::Term> terms;
  std::vector<int> term_local;  // local column of each term's first variable
  std::shared_ptr<Node> constant;
  std::vector<Range> support;   // union of the terms' columns, sorted and disjoint
  int support_size = 0;
  bool constant_coefficients = true;
  bool disjoint = true;  // no two terms share a column: blocks can be assigned, not summed
};

CompiledAffine compile_affine(const AffineExpr& e) {
  CompiledAffine a;
  a.rows = e.rows();
  a.terms = e.terms();
  a.constant = e.constant_part();
  std::vector<std::pair<int, int>> spans;
  for (const auto& t : a.terms) {
    spans.push_back({t.variable.start(), t.variable.start() + t.variable.size()});
    a.constant_coefficients = a.constant_coefficients && t.coefficient.is_constant();
  }
  std::sort(spans.begin(), spans.end());
  for (const auto& [begin, end] : spans) {
    if (!a.support.empty() && begin <= a.support.back().start + a.support.back().size) {
      Range& last = a.support.back();
      const int new_end = std::max(last.start + last.size, end);
      a.support_size += new_end - (last.start + last.size);
      last.size = new_end - last.start;
    } else {
      a.support.push_back({begin, end - begin, a.support_size});
      a.support_size += end - begin;
    }
  }
  int term_columns = 0;
  for (const auto& t : a.terms) term_columns += t.variable.size();
  a.disjoint = term_columns == a.support_size;
  for (const auto& t : a.terms) {
    for (const Range& r : a.support) {
      if (t.variable.start() >= r.start && t.variable.start() < r.start + r.size) {
        a.term_local.push_back(r.local + t.variable.start() - r.start);
        break;
      }
    }
  }
  return a;
}

// Writes the coefficients of `a` into rows [row0, row0 + a.rows) of `target`; `global`
// selects the columns of x (true) or the compact support columns (false).
// With disjoint terms the blocks are assigned (an identity term's off-diagonal zeros were
// written by the first call and never change); otherwise they are zeroed and summed.
template <typename Matrix>
void write_affine(const CompiledAffine& a, Matrix& target, int row0, bool global,
                  std::uint64_t epoch, bool first_write) {
  const bool sum = !a.disjoint;
  if (sum || first_write) {
    for (const Range& r : a.support) {
      target.block(row0, global ? r.start : r.local, a.rows, r.size).setZero();
    }
  }
  for (std::size_t k = 0; k < a.terms.size(); ++k) {
    const AffineExpr::Term& t = a.terms[k];
    const int col = global ? t.variable.start() : a.term_local[k];
    if (const auto* scale = t.coefficient.node()->identity_scale()) {
      const double s = (*scale)->value(epoch)(0, 0);
      for (int i = 0; i < a.rows; ++i) {
        if (sum) {
          target(row0 + i, col + i) += s;
        } else {
          target(row0 + i, col + i) = s;
        }
      }
    } else if (sum) {
      target.block(row0, col, a.rows, t.variable.size()) += t.coefficient.node()->value(epoch);
    } else {
      target.block(row0, col, a.rows, t.variable.size()) = t.coefficient.node()->value(epoch);
    }
  }
}

double entry(const std::shared_ptr<Node>& node, int i, std::uint64_t epoch) {
  const Eigen::MatrixXd& v = node->value(epoch);
  return v.rows() == 1 ? v(0, 0) : v(i, 0);
}

double offset(const CompiledAffine& a, int i, std::uint64_t epoch) {
  return a.constant ? a.constant->value(epoch)(i, 0) : 0.0;
}

// If `e` is α·x (one term, α a positive constant scaled identity) return α, else 0.
double bound_scale(const AffineExpr& e) {
  if (e.terms().size() != 1) return 0.0;
  const auto* scale = e.terms()[0].coefficient.node()->identity_scale();
  if (!scale || !(*scale)->is_constant()) return 0.0;
  const double alpha = (*scale)->value(1)(0, 0);
  return alpha > 0 ? alpha : 0.0;
}

void add_block(Eigen::MatrixXd& hessian, const std::vector<Range>& support, double w,
               const Eigen::MatrixXd& local) {
  for (const Range& r : support) {
    for (const Range& c : support) {
      hessian.block(r.start, c.start, r.size, c.size) += w * local.block(r.local, c.local, r.size, c.size);
    }
  }
}

void add_segment(Eigen::VectorXd& linear, const std::vector<Range>& support, double w,
                 const Eigen::VectorXd& local) {
  for (const Range& r : support) linear.segment(r.start, r.size) += w * local.segment(r.local, r.size);
}
}  // namespace

struct Problem::CompiledConstraint {
  enum class Target { kEquality, kInequality, kBound };
  ConstraintSpec::Kind kind;
  Target target;
  int row0 = 0;  // first equality / inequality row, or first variable for bounds
  CompiledAffine expr;
  std::shared_ptr<Node> lower, upper;
  double scale = 1.0;  // α of a bound α·x
  bool written = false;
  Eigen::VectorXd dual;  // one multiplier per row

  bool has_lower() const { return kind != ConstraintSpec::Kind::kUpper; }
  bool has_upper() const { return kind != ConstraintSpec::Kind::kLower; }
};

struct Problem::CompiledObjectiveTerm {
  QuadraticExpr::Kind kind;
  std::shared_ptr<Node> weight, form;
  CompiledAffine expr;
  bool identity = false;  // ‖α·x + c‖² with a single term: diagonal update only
  bool constant = true;
  Eigen::MatrixXd coefficients;  // expr's coefficients on its support (rows × s)
  Eigen::VectorXd offset;        // expr's constant (rows)
  Eigen::MatrixXd gram;          // Cᵀ C or Cᵀ Q̄ C (s × s)
  Eigen::MatrixXd symmetric;     // Q̄ = (Q + Qᵀ)/2 (rows × rows)
  Eigen::MatrixXd form_times;    // Q̄ C (rows × s)
  Eigen::VectorXd work;          // (s)
};

ProblemBuilder::ProblemBuilder() : clock_(std::make_shared<detail::Clock>()) {}

Variable ProblemBuilder::add_variables(int n, std::string name) {
  if (n <= 0) throw Error("qp: add_variables needs a positive size, got " + std::to_string(n));
  Variable v(n_, n);
  for (int i = 0; i < n; ++i) {
    variable_names_.push_back(n == 1 ? name : name + "[" + std::to_string(i) + "]");
  }
  n_ += n;
  return v;
}

Variable ProblemBuilder::add_variable(std::string name) { return add_variables(1, std::move(name)); }

Parameter<double> ProblemBuilder::add_scalar_parameter(std::function<double()> f) {
  auto node = detail::make_parameter_node(
      1, 1, [f = std::move(f)](Eigen::Ref<Eigen::MatrixXd> out) { out(0, 0) = f(); });
  return Parameter<double>(std::move(node), clock_);
}

Parameter<Eigen::VectorXd> ProblemBuilder::add_vector_parameter(
    int rows, std::function<void(Eigen::Ref<Eigen::VectorXd>)> f) {
  if (rows <= 0) throw Error("qp: a vector parameter needs a positive size, got " + std::to_string(rows));
  auto node = detail::make_parameter_node(
      rows, 1, [f = std::move(f)](Eigen::Ref<Eigen::MatrixXd> out) { f(out.col(0)); });
  return Parameter<Eigen::VectorXd>(std::move(node), clock_);
}

Parameter<Eigen::MatrixXd> ProblemBuilder::add_matrix_parameter(
    int rows, int cols, std::function<void(Eigen::Ref<Eigen::MatrixXd>)> f) {
  if (rows <= 0 || cols <= 0) {
    throw Error("qp: a matrix parameter needs positive sizes, got " + std::to_string(rows) + "x" +
                std::to_string(cols));
  }
  return Parameter<Eigen::MatrixXd>(detail::make_parameter_node(rows, cols, std::move(f)), clock_);
}

void ProblemBuilder::check(const AffineExpr& e, const std::string& what) const {
  for (const auto& t : e.terms()) {
    if (t.variable.start() + t.variable.size() > n_) {
      throw Error("qp: " + what + " uses variables [" + std::to_string(t.variable.start()) + ", " +
                  std::to_string(t.variable.start() + t.variable.size()) +
                  ") but this builder has only " + std::to_string(n_));
    }
  }
}

ConstraintId ProblemBuilder::add_constraint(const ConstraintSpec& constraint, std::string name) {
  const std::string what = "constraint " + std::to_string(constraints_.size()) +
                           (name.empty() ? "" : " (" + name + ")");
  check(constraint.expr, what);
  if (constraint.expr.terms().empty()) throw Error("qp: " + what + " involves no variable");
  constraints_.push_back(constraint);
  constraint_names_.push_back(std::move(name));
  return ConstraintId{int(constraints_.size()) - 1};
}

void ProblemBuilder::minimize(const QuadraticExpr& objective) {
  for (const auto& t : objective.terms()) check(t.expr, "the objective");
  objective_ += objective;
}

Problem::Problem(ProblemBuilder builder, ProblemOptions options)
    : options_(options), clock_(builder.clock_) {
  if (builder.n_ == 0) throw Error("qp: the problem has no variables");
  compile(builder);
}

Problem::Problem(Problem&&) noexcept = default;
Problem& Problem::operator=(Problem&&) noexcept = default;
Problem::~Problem() = default;

void Problem::compile(ProblemBuilder& builder) {
  const int n = builder.n_;
  int me = 0, mi = 0;
  std::vector<char> fixed(n, 0);
  std::vector<FixedVariablePresolve::Fixing> fixings;
  for (const ConstraintSpec& spec : builder.constraints_) {
    CompiledConstraint c;
    c.kind = spec.kind;
    c.expr = compile_affine(spec.expr);
    c.lower = spec.lower.node();
    c.upper = spec.upper.node();
    c.dual.setZero(c.expr.rows);
    const Variable& first = spec.expr.terms()[0].variable;
    if (spec.kind == ConstraintSpec::Kind::kEqual) {
      c.target = CompiledConstraint::Target::kEquality;
      c.row0 = me;
      bool fixes = options_.presolve && spec.expr.terms().size() == 1 &&
                   spec.expr.terms()[0].coefficient.node()->identity_scale() != nullptr;
      for (int i = 0; fixes && i < first.size(); ++i) fixes = !fixed[first.start() + i];
      if (fixes) {
        for (int i = 0; i < first.size(); ++i) {
          fixed[first.start() + i] = 1;
          fixings.push_back({me + i, first.start() + i});
        }
      }
      me += c.expr.rows;
    } else if (const double alpha = bound_scale(spec.expr); alpha > 0) {
      c.target = CompiledConstraint::Target::kBound;
      c.row0 = first.start();
      c.scale = alpha;
    } else {
      c.target = CompiledConstraint::Target::kInequality;
      c.row0 = mi;
      mi += c.expr.rows;
    }
    constraints_.push_back(std::move(c));
  }
  for (const QuadraticExpr::Term& term : builder.objective_.terms()) {
    CompiledObjectiveTerm t;
    t.kind = term.kind;
    t.weight = term.weight.node();
    t.form = term.form.node();
    t.expr = compile_affine(term.expr);
    t.constant = t.weight->is_constant() && t.expr.constant_coefficients &&
                 (!t.expr.constant || t.expr.constant->is_constant()) &&
                 (t.kind != QuadraticExpr::Kind::kQuadraticForm || t.form->is_constant());
    t.identity = t.kind == QuadraticExpr::Kind::kSquaredNorm && t.expr.terms.size() == 1 &&
                 t.expr.terms[0].coefficient.node()->identity_scale() != nullptr;
    const int rows = t.expr.rows, s = t.expr.support_size;
    t.coefficients.setZero(rows, s);
    t.offset.setZero(rows);
    t.gram.setZero(s, s);
    t.symmetric.setZero(rows, rows);
    t.form_times.setZero(rows, s);
    t.work.setZero(s);
    objective_terms_.push_back(std::move(t));
  }
  objective_constant_ = builder.objective_.constant();
  qp_.resize(n, me, mi);
  constant_hessian_.setZero(n, n);
  constant_linear_.setZero(n);
  solution_.resize(n, me, mi);
  if (options_.presolve) {
    presolve_ = FixedVariablePresolve(n, me, mi, fixings);
    reduced_.resize(presolve_.reduced_variables(), presolve_.reduced_equalities(), mi);
    reduced_solution_.resize(presolve_.reduced_variables(), presolve_.reduced_equalities(), mi);
  } else {
    presolve_ = FixedVariablePresolve(n, me, mi, {});
  }
  AutoSolverOptions solver_options;
  solver_options.method = options_.method;
  solver_options.active_set = options_.solver;
  solver_options.interior_point = options_.interior_point;
  set_solver(std::make_unique<AutoSolver>(solver_options));
}

void Problem::set_solver(std::unique_ptr<QpSolver> solver) {
  solver_ = std::move(solver);
  const DenseQp& s = solver_qp();
  solver_->reserve(s.num_variables(), s.num_equalities(), s.num_inequalities());
}

void Problem::write_constraint(CompiledConstraint& c, std::uint64_t epoch) {
  const int rows = c.expr.rows;
  using Target = CompiledConstraint::Target;
  switch (c.target) {
    case Target::kEquality:
      if (!c.written || !c.expr.constant_coefficients) write_affine(c.expr, qp_.eq_matrix, c.row0, true, epoch, !c.written);
      for (int i = 0; i < rows; ++i) qp_.eq_rhs[c.row0 + i] = entry(c.lower, i, epoch) - offset(c.expr, i, epoch);
      break;
    case Target::kInequality:
      if (!c.written || !c.expr.constant_coefficients) write_affine(c.expr, qp_.ineq_matrix, c.row0, true, epoch, !c.written);
      for (int i = 0; i < rows; ++i) {
        const double shift = offset(c.expr, i, epoch);
        qp_.ineq_lower[c.row0 + i] = c.has_lower() ? entry(c.lower, i, epoch) - shift : -kInf;
        qp_.ineq_upper[c.row0 + i] = c.has_upper() ? entry(c.upper, i, epoch) - shift : kInf;
      }
      break;
    case Target::kBound:
      for (int i = 0; i < rows; ++i) {
        const int j = c.row0 + i;
        const double shift = offset(c.expr, i, epoch);
        if (c.has_lower()) qp_.var_lower[j] = std::max(qp_.var_lower[j], (entry(c.lower, i, epoch) - shift) / c.scale);
        if (c.has_upper()) qp_.var_upper[j] = std::min(qp_.var_upper[j], (entry(c.upper, i, epoch) - shift) / c.scale);
      }
      break;
  }
  c.written = true;
}

void Problem::accumulate(CompiledObjectiveTerm& t, Eigen::MatrixXd& hessian,
                         Eigen::VectorXd& linear, double& constant, std::uint64_t epoch) {
  const double w = t.weight->value(epoch)(0, 0);
  const CompiledAffine& e = t.expr;
  if (e.constant) {
    t.offset = e.constant->value(epoch).col(0);
  }
  switch (t.kind) {
    case QuadraticExpr::Kind::kSquaredNorm:
      if (t.identity) {  // w‖αx + c‖²: H += 2wα² I, g += 2wα c
        const double alpha = (*e.terms[0].coefficient.node()->identity_scale())->value(epoch)(0, 0);
        const int start = e.terms[0].variable.start(), size = e.rows;
        hessian.diagonal().segment(start, size).array() += 2.0 * w * alpha * alpha;
        linear.segment(start, size) += (2.0 * w * alpha) * t.offset;
      } else {  // H += 2w CᵀC, g += 2w Cᵀc
        write_affine(e, t.coefficients, 0, false, epoch, true);
        if (e.rows <= 8) {  // few rows: a coefficient-wise product beats GEMM's packing
          t.gram.noalias() = t.coefficients.transpose().lazyProduct(t.coefficients);
        } else {
          t.gram.noalias() = t.coefficients.transpose() * t.coefficients;
        }
        add_block(hessian, e.support, 2.0 * w, t.gram);
        t.work.noalias() = t.coefficients.transpose() * t.offset;
        add_segment(linear, e.support, 2.0 * w, t.work);
      }
      constant += w * t.offset.squaredNorm();
      break;
    case QuadraticExpr::Kind::kQuadraticForm: {  // H += 2w CᵀQ̄C, g += 2w CᵀQ̄c
      const Eigen::MatrixXd& q = t.form->value(epoch);
      t.symmetric = 0.5 * (q + q.transpose());
      write_affine(e, t.coefficients, 0, false, epoch, true);
      t.form_times.noalias() = t.symmetric * t.coefficients;
      t.gram.noalias() = t.coefficients.transpose() * t.form_times;
      add_block(hessian, e.support, 2.0 * w, t.gram);
      t.work.noalias() = t.form_times.transpose() * t.offset;
      add_segment(linear, e.support, 2.0 * w, t.work);
      constant += w * t.offset.dot(t.symmetric * t.offset);
      break;
    }
    case QuadraticExpr::Kind::kLinear:  // g += w aᵀ
      write_affine(e, t.coefficients, 0, false, epoch, true);
      t.work = t.coefficients.row(0).transpose();
      add_segment(linear, e.support, w, t.work);
      constant += w * t.offset[0];
      break;
  }
}

void Problem::update() {
  const std::uint64_t epoch = ++clock_->epoch;
  qp_.var_lower.setConstant(-kInf);
  qp_.var_upper.setConstant(kInf);
  for (CompiledConstraint& c : constraints_) write_constraint(c, epoch);
  if (!evaluated_once_) {
    objective_constant_terms_ = objective_constant_;  // the builder's constant
    for (CompiledObjectiveTerm& t : objective_terms_) {
      if (t.constant) accumulate(t, constant_hessian_, constant_linear_, objective_constant_terms_, epoch);
    }
    evaluated_once_ = true;
  }
  qp_.hessian = constant_hessian_;
  qp_.linear = constant_linear_;
  double constant = objective_constant_terms_;
  for (CompiledObjectiveTerm& t : objective_terms_) {
    if (!t.constant) accumulate(t, qp_.hessian, qp_.linear, constant, epoch);
  }
  objective_constant_ = constant;
  if (options_.presolve) presolve_status_ = presolve_.reduce(qp_, reduced_, reduced_solution_);
}

const QpSolution& Problem::solve() {
  update();
  if (!options_.presolve) {
    solver_->solve(qp_, solution_);
  } else if (presolve_status_ != QpStatus::kOptimal) {
    solution_.status = presolve_status_;
    solution_.iterations = 0;
    solution_.set_message("%s", reduced_solution_.message().data());
    solution_.invalidate();
  } else if (solver_->solve(reduced_, reduced_solution_) == QpStatus::kOptimal) {
    presolve_.expand(qp_, reduced_solution_, solution_);
    solution_.set_message("%s (presolve fixed %d variables)", reduced_solution_.message().data(),
                          presolve_.fixed_variables());
  } else {
    solution_.status = reduced_solution_.status;
    solution_.iterations = reduced_solution_.iterations;
    solution_.set_message("%s", reduced_solution_.message().data());
    solution_.invalidate();
  }
  fill_constraint_duals();
  return solution_;
}

void Problem::fill_constraint_duals() {
  const bool optimal = solution_.status == QpStatus::kOptimal;
  using Target = CompiledConstraint::Target;
  for (CompiledConstraint& c : constraints_) {
    if (!optimal) {
      c.dual.setConstant(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    switch (c.target) {
      case Target::kEquality: c.dual = solution_.eq_dual.segment(c.row0, c.expr.rows); break;
      case Target::kInequality: c.dual = solution_.ineq_dual.segment(c.row0, c.expr.rows); break;
      case Target::kBound:
        for (int i = 0; i < c.expr.rows; ++i) {
          double y = solution_.var_dual[c.row0 + i];
          if (!c.has_upper()) y = std::min(y, 0.0);
          if (!c.has_lower()) y = std::max(y, 0.0);
          c.dual[i] = y / c.scale;
        }
        break;
    }
  }
}

double Problem::objective_value() const { return solution_.objective + objective_constant_; }

Eigen::VectorBlock<const Eigen::VectorXd> Problem::value(const Variable& v) const {
  // A Variable of another builder indexes past this problem's x (found by the Python argument fuzz).
  if (v.start() < 0 || v.size() < 0 || v.start() + v.size() > solution_.x.size())
    throw Error("qp: variable [" + std::to_string(v.start()) + ", " + std::to_string(v.start() + v.size()) +
                ") is not one of this problem's " + std::to_string(solution_.x.size()) + " variables");
  return solution_.x.segment(v.start(), v.size());
}

Eigen::VectorBlock<const Eigen::VectorXd> Problem::dual(ConstraintId c) const {
  if (c.index < 0 || c.index >= int(constraints_.size())) {
    throw Error("qp: unknown constraint id " + std::to_string(c.index));
  }
  const Eigen::VectorXd& d = constraints_[c.index].dual;
  return d.segment(0, d.size());
}

}  // namespace robodyn::qp
