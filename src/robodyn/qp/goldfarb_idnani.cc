// Goldfarb–Idnani dual active-set method; see goldfarb_idnani.h for the algorithm and
// reference. Notation follows the paper: N are the active normals (signed so that every
// active constraint reads nᵀx ≥ b, or = b), u ≥ 0 their multipliers with H x + g = N u,
// d = Jᵀ n_p, z = J₂ d₂ the primal and r = R⁻¹ d₁ the dual step directions.
#include "robodyn/qp/goldfarb_idnani.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace robodyn::qp {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int8_t kInactive = 0;
constexpr int8_t kDependentEquality = 2;

// Bounds may be infinite only towards "no bound": lower = −∞ or upper = +∞. NaN, a lower
// bound of +∞ or an upper bound of −∞ are invalid data.
bool valid_bounds(const Eigen::Ref<const Eigen::VectorXd>& lower,
                  const Eigen::Ref<const Eigen::VectorXd>& upper) {
  for (Eigen::Index i = 0; i < lower.size(); ++i) {
    if (std::isnan(lower[i]) || std::isnan(upper[i]) || lower[i] == kInf || upper[i] == -kInf) {
      return false;
    }
  }
  return true;
}

// The Givens rotation (c, s) with c·a + s·b = r ≥ 0 and −s·a + c·b = 0.
struct Givens {
  double c, s, r;
};
Givens make_givens(double a, double b) {
  const double r = std::sqrt(a * a + b * b);
  return {a / r, b / r, r};
}

// x ← c·x + s·y, y ← −s·x + c·y over `length` contiguous entries: the same map that the
// rotation applies to (a, b), so products with the rotated vectors stay consistent. Three
// vectorized passes through a scratch buffer (Eigen's generic rotation kernel costs as much
// in set-up as in arithmetic at these lengths, and a fused scalar loop is not vectorized
// at -O2).
void rotate(double* x, double* y, int length, const Givens& g, Eigen::VectorXd& scratch) {
  Eigen::Map<Eigen::ArrayXd> a(x, length), b(y, length);
  auto t = scratch.head(length).array();
  t = a;
  a = g.c * a + g.s * b;
  b = g.c * b - g.s * t;
}
}  // namespace

GoldfarbIdnaniSolver::GoldfarbIdnaniSolver(GoldfarbIdnaniOptions options) : options_(options) {}

void GoldfarbIdnaniSolver::set_options(const GoldfarbIdnaniOptions& options) {
  if (options.hessian_regularization != options_.hessian_regularization) factor_valid_ = false;
  options_ = options;
}

void GoldfarbIdnaniSolver::reserve(int n, int me, int mi) {
  n_ = n;
  me_ = me;
  mi_ = mi;
  factored_hessian_.setZero(n, n);
  cholesky_.setZero(n, n);
  j_initial_.setZero(n, n);
  inverse_.setZero(n, n);
  top_.assign(n, 0);
  last_nonzero_.assign(me + mi, n - 1);
  eq_order_.assign(me, 0);
  j_.setZero(n, n);
  r_.setZero(n, n);
  x_.setZero(n);
  x_free_.setZero(n);
  d_.setZero(n);
  z_.setZero(n);
  rotation_scratch_.setZero(n);
  r_step_.setZero(n);
  u_.setZero(n);
  work_.setZero(n);
  ineq_value_.setZero(mi);
  ineq_norm_.setZero(mi);
  active_.assign(n, -1);
  active_side_.assign(n, 0);
  state_.assign(me + mi + n, kInactive);
  previous_active_.assign(n, -1);
  previous_side_.assign(n, 0);
  previous_count_ = 0;
  factor_valid_ = false;
  q_ = 0;
}

void GoldfarbIdnaniSolver::forget_warm_start() {
  previous_count_ = 0;
  factor_valid_ = false;
}

GoldfarbIdnaniSolver::ConstraintRef GoldfarbIdnaniSolver::ref(int id, int side) const {
  if (id < me_) return {ConstraintRef::Kind::kEquality, id, 1};
  if (id < me_ + mi_) return {ConstraintRef::Kind::kGeneralRow, id - me_, side};
  return {ConstraintRef::Kind::kBound, id - me_ - mi_, side};
}

double GoldfarbIdnaniSolver::normal_dot(const DenseQp& qp, const ConstraintRef& c,
                                        const Eigen::VectorXd& v) const {
  switch (c.kind) {
    case ConstraintRef::Kind::kEquality: return qp.eq_matrix.row(c.index).dot(v);
    case ConstraintRef::Kind::kGeneralRow: return c.side * qp.ineq_matrix.row(c.index).dot(v);
    case ConstraintRef::Kind::kBound: break;
  }
  return c.side * v[c.index];
}

double GoldfarbIdnaniSolver::rhs(const DenseQp& qp, const ConstraintRef& c) const {
  switch (c.kind) {
    case ConstraintRef::Kind::kEquality: return qp.eq_rhs[c.index];
    case ConstraintRef::Kind::kGeneralRow:
      return c.side > 0 ? qp.ineq_lower[c.index] : -qp.ineq_upper[c.index];
    case ConstraintRef::Kind::kBound: break;
  }
  return c.side > 0 ? qp.var_lower[c.index] : -qp.var_upper[c.index];
}

void GoldfarbIdnaniSolver::compute_d(const DenseQp& qp, const ConstraintRef& c) {
  if (c.kind == ConstraintRef::Kind::kBound) {  // the normal is ±e_i: d is a row of J
    if (c.side > 0) {
      d_ = j_.row(c.index).transpose();
    } else {
      d_ = -j_.row(c.index).transpose();
    }
    return;
  }
  const bool equality = c.kind == ConstraintRef::Kind::kEquality;
  const auto row = equality ? qp.eq_matrix.row(c.index) : qp.ineq_matrix.row(c.index);
  const int last = last_nonzero_[equality ? c.index : me_ + c.index];
  if (last >= n_ - 1) {
    d_.noalias() = j_.transpose() * row.transpose();
  } else {  // column k of J is zero above top_[k]; the row is zero after `last`
    for (int k = 0; k < n_; ++k) {
      const int t = top_[k];
      d_[k] = t > last ? 0.0 : j_.col(k).segment(t, last - t + 1).dot(row.segment(t, last - t + 1));
    }
  }
  if (c.side < 0) d_ = -d_;
}

// ‖d₂‖²: the squared part of the new normal outside the span of the q active normals.
double GoldfarbIdnaniSolver::outside_active_span() const {
  return d_.tail(n_ - q_).squaredNorm();
}

// The one dependency test (used when adding and when stepping): the normal is dependent
// when its part outside the active span is below dependency_tolerance of the whole.
bool GoldfarbIdnaniSolver::is_dependent(double outside) const {
  const double tol = options_.dependency_tolerance;
  return q_ >= n_ || outside == 0.0 || outside <= tol * tol * d_.squaredNorm();
}

// Adds constraint c (whose d = Jᵀn is in d_) at position q: Givens rotations zero d[q+1..n)
// and are applied to the columns of J; column q of R becomes d[0..q]. Returns false (and
// changes nothing) when the constraint is linearly dependent on the active set.
bool GoldfarbIdnaniSolver::add_active(int c, int side) {
  const int n = n_;
  const int q = q_;
  if (q >= n || is_dependent(outside_active_span())) return false;
  for (int i = n - 1; i > q; --i) {
    if (d_[i] == 0.0) continue;
    const Givens g = make_givens(d_[i - 1], d_[i]);
    d_[i - 1] = g.r;
    d_[i] = 0.0;
    const int t = std::min(top_[i - 1], top_[i]);
    rotate(&j_(t, i - 1), &j_(t, i), n - t, g, rotation_scratch_);
    top_[i - 1] = top_[i] = t;
  }
  r_.col(q).head(q + 1) = d_.head(q + 1);
  active_[q] = c;
  active_side_[q] = static_cast<int8_t>(side);
  state_[c] = static_cast<int8_t>(side);
  q_ = q + 1;
  return true;
}

// Removes the active constraint at `position`: its column leaves R, and Givens rotations on
// rows j, j+1 restore the triangle (applied to the columns of J as well).
void GoldfarbIdnaniSolver::remove_active(int position) {
  const int q = q_;
  state_[active_[position]] = kInactive;
  for (int j = position; j + 1 < q; ++j) {
    active_[j] = active_[j + 1];
    active_side_[j] = active_side_[j + 1];
    u_[j] = u_[j + 1];
    r_.col(j).head(j + 2) = r_.col(j + 1).head(j + 2);
  }
  for (int j = position; j + 1 < q; ++j) {
    const Givens g = make_givens(r_(j, j), r_(j + 1, j));
    r_(j, j) = g.r;
    r_(j + 1, j) = 0.0;
    for (int k = j + 1; k + 1 < q; ++k) {  // rows j, j+1 of R, remaining columns
      const double a = r_(j, k), b = r_(j + 1, k);
      r_(j, k) = g.c * a + g.s * b;
      r_(j + 1, k) = g.c * b - g.s * a;
    }
    const int t = std::min(top_[j], top_[j + 1]);
    rotate(&j_(t, j), &j_(t, j + 1), n_ - t, g, rotation_scratch_);
    top_[j] = top_[j + 1] = t;
  }
  q_ = q - 1;
}

// The minimum of the objective subject to the active constraints as equalities, from the
// factors: v = R⁻ᵀ(b − Nᵀx_free), x = x_free + J₁ v, u = R⁻¹ v.
void GoldfarbIdnaniSolver::solve_on_active_set(const DenseQp& qp) {
  const int q = q_;
  for (int j = 0; j < q; ++j) {
    const ConstraintRef c = ref(active_[j], active_side_[j]);
    work_[j] = rhs(qp, c) - normal_dot(qp, c, x_free_);
  }
  auto v = work_.head(q);
  r_.topLeftCorner(q, q).triangularView<Eigen::Upper>().transpose().solveInPlace(v);
  x_ = x_free_;
  x_.noalias() += j_.leftCols(q) * v;
  u_.head(q) = v;
  r_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(u_.head(q));
}

void GoldfarbIdnaniSolver::describe(const ConstraintRef& c, char* out, int size) const {
  const char* side = c.side > 0 ? "lower" : "upper";
  switch (c.kind) {
    case ConstraintRef::Kind::kEquality:
      std::snprintf(out, size, "equality row %d", c.index);
      return;
    case ConstraintRef::Kind::kGeneralRow:
      std::snprintf(out, size, "%s bound of constraint row %d", side, c.index);
      return;
    case ConstraintRef::Kind::kBound: break;
  }
  std::snprintf(out, size, "%s bound of variable %d", side, c.index);
}

// Adds multiplier·(the constraint's normal, signed as written) to the dual vectors, in the
// sign convention of dense_qp.h: a constraint read as side·row·x ≥ rhs with multiplier
// λ ≥ 0 has the dual y = −side·λ.
void GoldfarbIdnaniSolver::add_to_dual(const ConstraintRef& c, double multiplier,
                                       QpSolution& solution) const {
  const double y = -c.side * multiplier;
  switch (c.kind) {
    case ConstraintRef::Kind::kEquality: solution.eq_dual[c.index] += y; return;
    case ConstraintRef::Kind::kGeneralRow: solution.ineq_dual[c.index] += y; return;
    case ConstraintRef::Kind::kBound: break;
  }
  solution.var_dual[c.index] += y;
}

// Sizes, NaN, crossed bounds and empty rows: everything that can be decided before factoring.
// Returns kOptimal when the solve may go on.
QpStatus GoldfarbIdnaniSolver::check_input(const DenseQp& qp, QpSolution& solution) {
  const int n = qp.num_variables();
  const int me = qp.num_equalities();
  const int mi = qp.num_inequalities();
  if (qp.hessian.rows() != n || qp.hessian.cols() != n || qp.eq_matrix.rows() != me ||
      qp.eq_matrix.cols() != n || qp.ineq_matrix.rows() != mi || qp.ineq_matrix.cols() != n ||
      qp.ineq_upper.size() != mi || qp.var_lower.size() != n || qp.var_upper.size() != n) {
    solution.set_message(
        "invalid input: inconsistent sizes (n = %d from the linear term; hessian %dx%d, "
        "eq_matrix %dx%d, ineq_matrix %dx%d, var bounds %d/%d)",
        n, int(qp.hessian.rows()), int(qp.hessian.cols()), int(qp.eq_matrix.rows()),
        int(qp.eq_matrix.cols()), int(qp.ineq_matrix.rows()), int(qp.ineq_matrix.cols()),
        int(qp.var_lower.size()), int(qp.var_upper.size()));
    return QpStatus::kInvalidInput;
  }
  if (n != n_ || me != me_ || mi != mi_) reserve(n, me, mi);
  if (!qp.hessian.allFinite() || !qp.linear.allFinite() || !qp.eq_matrix.allFinite() ||
      !qp.eq_rhs.allFinite() || !qp.ineq_matrix.allFinite() || !valid_bounds(qp.ineq_lower, qp.ineq_upper) ||
      !valid_bounds(qp.var_lower, qp.var_upper)) {
    solution.set_message("invalid input: the problem data contain NaN or infinite values "
                         "(only bounds may be infinite: lower = -inf, upper = +inf)");
    return QpStatus::kInvalidInput;
  }
  const double tol = options_.feasibility_tolerance;
  for (int i = 0; i < n; ++i) {
    if (qp.var_lower[i] > qp.var_upper[i]) {
      solution.set_message("infeasible: variable %d has lower bound %g > upper bound %g", i,
                           qp.var_lower[i], qp.var_upper[i]);
      solution.invalidate();
      return QpStatus::kInfeasible;
    }
  }
  ineq_norm_.noalias() = qp.ineq_matrix.rowwise().norm();
  for (int k = 0; k < mi; ++k) {
    if (qp.ineq_lower[k] > qp.ineq_upper[k]) {
      solution.set_message("infeasible: constraint row %d has lower bound %g > upper bound %g",
                           k, qp.ineq_lower[k], qp.ineq_upper[k]);
      solution.invalidate();
      return QpStatus::kInfeasible;
    }
    if (ineq_norm_[k] == 0.0 && (qp.ineq_lower[k] > tol || qp.ineq_upper[k] < -tol)) {
      solution.set_message("infeasible: constraint row %d is all zeros but requires %g <= 0 <= %g",
                           k, qp.ineq_lower[k], qp.ineq_upper[k]);
      solution.invalidate();
      solution.eq_dual.setZero();
      solution.ineq_dual.setZero();
      solution.var_dual.setZero();
      solution.ineq_dual[k] = qp.ineq_lower[k] > tol ? -1.0 : 1.0;  // Farkas: 0·x = 0 ∉ [l, u]
      return QpStatus::kInfeasible;
    }
  }
  return QpStatus::kOptimal;
}

// x = −H⁻¹g = −J₀J₀ᵀg, J = J₀, an empty active set, and the last non-zero of every row.
void GoldfarbIdnaniSolver::start_from_unconstrained_minimum(const DenseQp& qp) {
  const int n = n_;
  work_.noalias() = j_initial_.triangularView<Eigen::Lower>().transpose() * qp.linear;
  x_free_.noalias() = j_initial_.triangularView<Eigen::Lower>() * work_;
  x_free_ = -x_free_;
  j_ = j_initial_;
  for (int k = 0; k < n; ++k) top_[k] = k;
  q_ = 0;
  std::fill(state_.begin(), state_.end(), kInactive);
  for (int c = 0; c < me_ + mi_; ++c) {
    const auto row = c < me_ ? qp.eq_matrix.row(c) : qp.ineq_matrix.row(c - me_);
    int last = n - 1;
    while (last > 0 && row[last] == 0.0) --last;
    last_nonzero_[c] = last;
  }
}

// Adds the equalities (never dropped later), sparsest first. Dependent ones are skipped and
// must be consistent with the others at their minimum; an inconsistent one is infeasible,
// certified by its combination with the rows it depends on (row_i − Σ r_j row_j = 0 while
// the right-hand sides disagree).
QpStatus GoldfarbIdnaniSolver::add_equalities(const DenseQp& qp, QpSolution& solution) {
  for (int i = 0; i < me_; ++i) eq_order_[i] = i;
  std::sort(eq_order_.begin(), eq_order_.end(), [this](int a, int b) {
    return last_nonzero_[a] != last_nonzero_[b] ? last_nonzero_[a] < last_nonzero_[b] : a < b;
  });
  bool any_dependent = false;
  for (int i : eq_order_) {
    compute_d(qp, ref(i, 1));
    if (!add_active(i, 1)) {
      state_[i] = kDependentEquality;
      any_dependent = true;
    }
  }
  if (!any_dependent) return QpStatus::kOptimal;
  solve_on_active_set(qp);
  const double tol = options_.feasibility_tolerance;
  for (int i = 0; i < me_; ++i) {
    if (state_[i] != kDependentEquality) continue;
    const double residual = qp.eq_matrix.row(i).dot(x_) - qp.eq_rhs[i];
    if (std::abs(residual) <= tol * std::max(1.0, qp.eq_matrix.row(i).norm())) continue;
    solution.set_message(
        "infeasible: equality row %d is linearly dependent on the other equalities but "
        "inconsistent with them (residual %g)",
        i, residual);
    solution.invalidate();
    solution.eq_dual.setZero();
    solution.ineq_dual.setZero();
    solution.var_dual.setZero();
    compute_d(qp, ref(i, 1));
    r_step_.head(q_) = d_.head(q_);
    r_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>().solveInPlace(r_step_.head(q_));
    const double sign = residual > 0 ? 1.0 : -1.0;  // support bᵀy = −|residual| < 0
    solution.eq_dual[i] = sign;
    for (int j = 0; j < q_; ++j) solution.eq_dual[active_[j]] -= sign * r_step_[j];
    const double largest = solution.eq_dual.lpNorm<Eigen::Infinity>();
    solution.eq_dual /= largest;
    return QpStatus::kInfeasible;
  }
  return QpStatus::kOptimal;
}

// Adds the previous optimum's active inequalities, takes the minimum on that set and drops
// negative multipliers until the pair is dual feasible.
void GoldfarbIdnaniSolver::hot_start(const DenseQp& qp) {
  if (options_.warm_start) {
    for (int k = 0; k < previous_count_; ++k) {
      const int id = previous_active_[k];
      const ConstraintRef c = ref(id, previous_side_[k]);
      if (!std::isfinite(rhs(qp, c))) continue;
      if (c.kind == ConstraintRef::Kind::kGeneralRow && ineq_norm_[c.index] == 0.0) continue;
      compute_d(qp, c);
      add_active(id, c.side);
    }
  }
  solve_on_active_set(qp);
  while (q_ > 0) {
    int worst = -1;
    double worst_u = 0.0;
    for (int j = 0; j < q_; ++j) {
      if (active_[j] >= me_ && u_[j] < worst_u) {
        worst_u = u_[j];
        worst = j;
      }
    }
    if (worst < 0) break;
    remove_active(worst);
    solve_on_active_set(qp);
  }
}

// The inactive constraint with the most negative normalized slack (general rows divided by
// max(1, ‖row‖)); false when none is violated by more than the feasibility tolerance.
bool GoldfarbIdnaniSolver::most_violated(const DenseQp& qp, int& id, int& side) {
  const int me = me_, mi = mi_;
  id = -1;
  side = 0;
  double worst = 0.0;
  if (mi > 0) ineq_value_.noalias() = qp.ineq_matrix * x_;
  for (int k = 0; k < mi; ++k) {
    const int c = me + k;
    if (state_[c] != kInactive || ineq_norm_[k] == 0.0) continue;
    const double scale = 1.0 / std::max(1.0, ineq_norm_[k]);
    const double below = (ineq_value_[k] - qp.ineq_lower[k]) * scale;
    const double above = (qp.ineq_upper[k] - ineq_value_[k]) * scale;
    if (below < worst) { worst = below; id = c; side = 1; }
    if (above < worst) { worst = above; id = c; side = -1; }
  }
  for (int i = 0; i < n_; ++i) {
    const int c = me + mi + i;
    if (state_[c] != kInactive) continue;
    const double below = x_[i] - qp.var_lower[i];
    const double above = qp.var_upper[i] - x_[i];
    if (below < worst) { worst = below; id = c; side = 1; }
    if (above < worst) { worst = above; id = c; side = -1; }
  }
  return id >= 0 && worst < -options_.feasibility_tolerance;
}

// Steps towards satisfying constraint p (primal along z = J₂d₂, dual along r = R⁻¹d₁),
// dropping constraints whose multiplier reaches zero, until p can be added.
QpStatus GoldfarbIdnaniSolver::satisfy(const DenseQp& qp, int p, int p_side,
                                       QpSolution& solution) {
  const ConstraintRef cp = ref(p, p_side);
  const int n = n_;
  double slack = normal_dot(qp, cp, x_) - rhs(qp, cp);
  double u_plus = 0.0;
  for (;;) {
    if (++solution.iterations > options_.max_iterations) {
      solution.set_message("max iterations: %d active-set changes without reaching the "
                           "optimum (options.max_iterations)",
                           options_.max_iterations);
      return QpStatus::kMaxIterations;
    }
    const int q = q_;
    compute_d(qp, cp);
    const double outside = outside_active_span();
    const bool dependent = is_dependent(outside);
    r_step_.head(q) = d_.head(q);
    r_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(r_step_.head(q));
    double t_partial = kInf;
    int drop = -1;
    for (int j = 0; j < q; ++j) {
      if (active_[j] < me_ || r_step_[j] <= 0.0) continue;
      const double t = u_[j] / r_step_[j];
      if (t < t_partial) {
        t_partial = t;
        drop = j;
      }
    }
    const double t_full = dependent ? kInf : -slack / outside;
    if (t_full == kInf && t_partial == kInf) {
      return infeasible_with_certificate(qp, p, p_side, slack, solution);
    }
    const double t = std::min(t_full, t_partial);
    if (!dependent) {
      z_.noalias() = j_.rightCols(n - q) * d_.tail(n - q);
      x_.noalias() += t * z_;
      slack += t * outside;
    }
    u_.head(q).noalias() -= t * r_step_.head(q);
    u_plus += t;
    if (t_full <= t_partial) {
      add_active(p, p_side);  // d_ still holds Jᵀn_p for the current J
      u_[q_ - 1] = u_plus;
      return QpStatus::kOptimal;
    }
    remove_active(drop);
  }
}

// p is violated (by −slack) and its normal is a combination n_p = Σ r_j n_j of the active
// normals with r_j ≤ 0 on every active inequality (r = R⁻¹d₁ in r_step_). Then λ_p = 1,
// λ_j = −r_j is a Farkas certificate: Σ λ n = 0 with λ ≥ 0 on inequalities, while
// Σ λ b = b_p − n_pᵀx = −slack > 0 (the active constraints are tight at x). It is written
// into the duals, scaled to a largest entry of 1.
QpStatus GoldfarbIdnaniSolver::infeasible_with_certificate(const DenseQp& qp, int p, int p_side,
                                                           double slack, QpSolution& solution) {
  char what[96];
  const ConstraintRef cp = ref(p, p_side);
  describe(cp, what, sizeof what);
  solution.set_message(
      "infeasible: the %s is violated by %g and cannot be satisfied together with the "
      "%d active constraints",
      what, -slack, q_);
  solution.invalidate();
  solution.eq_dual.setZero();
  solution.ineq_dual.setZero();
  solution.var_dual.setZero();
  add_to_dual(cp, 1.0, solution);
  for (int j = 0; j < q_; ++j) add_to_dual(ref(active_[j], active_side_[j]), -r_step_[j], solution);
  const double largest = std::max({solution.eq_dual.lpNorm<Eigen::Infinity>(),
                                   solution.ineq_dual.lpNorm<Eigen::Infinity>(),
                                   solution.var_dual.lpNorm<Eigen::Infinity>()});
  solution.eq_dual /= largest;
  solution.ineq_dual /= largest;
  solution.var_dual /= largest;
  return QpStatus::kInfeasible;
}

QpStatus GoldfarbIdnaniSolver::solve(const DenseQp& qp, QpSolution& solution) {
  const int n = qp.num_variables();
  const int me = qp.num_equalities();
  const int mi = qp.num_inequalities();
  solution.iterations = 0;
  if (solution.x.size() != n || solution.eq_dual.size() != me ||
      solution.ineq_dual.size() != mi || solution.var_dual.size() != n) {
    solution.resize(n, me, mi);
  }
  // On failure every number is NaN, except the Farkas certificate of an infeasible problem
  // (written into the duals by the step that proved it).
  // (written into the duals by the step that proved it; the other infeasible exits
  // invalidate everything themselves).
  auto fail = [&](QpStatus status) {
    solution.status = status;
    if (status != QpStatus::kInfeasible) solution.invalidate();
    return status;
  };
  QpStatus status = check_input(qp, solution);
  if (status != QpStatus::kOptimal) return fail(status);
  if (!factor_hessian(qp, solution)) return fail(QpStatus::kNotConvex);
  start_from_unconstrained_minimum(qp);
  status = add_equalities(qp, solution);
  if (status != QpStatus::kOptimal) return fail(status);
  hot_start(qp);
  int p = -1, p_side = 0;
  while (most_violated(qp, p, p_side)) {
    status = satisfy(qp, p, p_side, solution);
    if (status != QpStatus::kOptimal) return fail(status);
  }
  return finish(qp, solution);
}

QpStatus GoldfarbIdnaniSolver::finish(const DenseQp& qp, QpSolution& solution) {
  const double eps = options_.hessian_regularization;
  if (eps > 0 && eps * x_.lpNorm<Eigen::Infinity>() >
                     options_.unbounded_tolerance * (1.0 + qp.linear.lpNorm<Eigen::Infinity>())) {
    solution.set_message(
        "unbounded: the solution is held only by the Hessian regularization (%g * |x| = %g); "
        "the objective decreases without bound on the feasible set",
        eps, eps * x_.lpNorm<Eigen::Infinity>());
    previous_count_ = 0;
    solution.status = QpStatus::kUnbounded;
    solution.invalidate();
    return solution.status;
  }
  solution.x = x_;
  solution.eq_dual.setZero();
  solution.ineq_dual.setZero();
  solution.var_dual.setZero();
  previous_count_ = 0;
  for (int j = 0; j < q_; ++j) {
    const ConstraintRef c = ref(active_[j], active_side_[j]);
    add_to_dual(c, u_[j], solution);
    if (c.kind == ConstraintRef::Kind::kEquality) continue;
    previous_active_[previous_count_] = active_[j];
    previous_side_[previous_count_] = static_cast<int8_t>(c.side);
    ++previous_count_;
  }
  solution.objective = qp.objective(x_);
  solution.status = QpStatus::kOptimal;
  solution.set_message("optimal: %d active constraints, %d iterations", q_,
                       solution.iterations);
  return solution.status;
}

}  // namespace robodyn::qp
