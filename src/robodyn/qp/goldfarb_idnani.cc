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

bool finite_or_nan_free(const Eigen::Ref<const Eigen::VectorXd>& v) {
  return !v.array().isNaN().any();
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

double GoldfarbIdnaniSolver::normal_dot(const DenseQp& qp, int c, int side,
                                        const Eigen::VectorXd& v) const {
  if (c < me_) return qp.eq_matrix.row(c).dot(v);
  if (c < me_ + mi_) return side * qp.ineq_matrix.row(c - me_).dot(v);
  return side * v[c - me_ - mi_];
}

double GoldfarbIdnaniSolver::rhs(const DenseQp& qp, int c, int side) const {
  if (c < me_) return qp.eq_rhs[c];
  if (c < me_ + mi_) return side > 0 ? qp.ineq_lower[c - me_] : -qp.ineq_upper[c - me_];
  return side > 0 ? qp.var_lower[c - me_ - mi_] : -qp.var_upper[c - me_ - mi_];
}

void GoldfarbIdnaniSolver::compute_d(const DenseQp& qp, int c, int side) {
  if (c < me_ + mi_) {
    const auto row = c < me_ ? qp.eq_matrix.row(c) : qp.ineq_matrix.row(c - me_);
    const int last = last_nonzero_[c];
    if (last >= n_ - 1) {
      d_.noalias() = j_.transpose() * row.transpose();
    } else {  // column k of J is zero above top_[k]; the row is zero after `last`
      for (int k = 0; k < n_; ++k) {
        const int t = top_[k];
        d_[k] = t > last ? 0.0 : j_.col(k).segment(t, last - t + 1).dot(row.segment(t, last - t + 1));
      }
    }
    if (side < 0) d_ = -d_;
  } else {
    const int i = c - me_ - mi_;
    if (side > 0) {
      d_ = j_.row(i).transpose();
    } else {
      d_ = -j_.row(i).transpose();
    }
  }
}

// Adds constraint c (whose d = Jᵀn is in d_) at position q: Givens rotations zero d[q+1..n)
// and are applied to the columns of J; column q of R becomes d[0..q]. Returns false (and
// changes nothing) when the constraint is linearly dependent on the active set.
bool GoldfarbIdnaniSolver::add_active(int c, int side) {
  const int n = n_;
  const int q = q_;
  if (q >= n) return false;
  const double outside = d_.tail(n - q).squaredNorm();
  const double tol = options_.dependency_tolerance;
  if (outside <= tol * tol * d_.squaredNorm() || outside == 0.0) return false;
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
    work_[j] = rhs(qp, active_[j], active_side_[j]) -
               normal_dot(qp, active_[j], active_side_[j], x_free_);
  }
  auto v = work_.head(q);
  r_.topLeftCorner(q, q).triangularView<Eigen::Upper>().transpose().solveInPlace(v);
  x_ = x_free_;
  x_.noalias() += j_.leftCols(q) * v;
  u_.head(q) = v;
  r_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(u_.head(q));
}

void GoldfarbIdnaniSolver::describe(const DenseQp& qp, int c, int side, char* out,
                                    int size) const {
  if (c < me_) {
    std::snprintf(out, size, "equality row %d", c);
  } else if (c < me_ + mi_) {
    std::snprintf(out, size, "%s bound of constraint row %d", side > 0 ? "lower" : "upper",
                  c - me_);
  } else {
    std::snprintf(out, size, "%s bound of variable %d", side > 0 ? "lower" : "upper",
                  c - me_ - mi_);
  }
}

bool GoldfarbIdnaniSolver::factor_hessian(const DenseQp& qp, QpSolution& solution) {
  const double eps = options_.hessian_regularization;
  if (factor_valid_ && eps == factored_regularization_ &&
      qp.hessian == factored_hessian_) {
    reused_factorization_ = true;
    return true;
  }
  reused_factorization_ = false;
  factor_valid_ = false;
  factored_hessian_ = qp.hessian;
  const int n = n_;
  for (int j = 0; j < n; ++j) {  // L̃ factors the reversed lower triangle: P H P
    for (int i = j; i < n; ++i) cholesky_(i, j) = qp.hessian(n - 1 - j, n - 1 - i);
  }
  cholesky_.diagonal().array() += eps;
  // Left-looking Cholesky, one matrix-vector product per column: at these sizes it beats
  // Eigen's blocked LLT, whose 8-wide blocks spend more in packing than in arithmetic.
  // A pivot at rounding level (≤ ε·max diag) means H is singular to working precision.
  const double pivot_floor =
      std::numeric_limits<double>::epsilon() * (n > 0 ? cholesky_.diagonal().cwiseAbs().maxCoeff() : 0.0);
  bool positive_definite = true;
  int failed_variable = -1;
  double failed_pivot = 0.0;
  for (int j = 0; j < n && positive_definite; ++j) {
    if (j > 0) {
      cholesky_.col(j).tail(n - j).noalias() -=
          cholesky_.block(j, 0, n - j, j) * cholesky_.row(j).head(j).transpose();
    }
    const double pivot = cholesky_(j, j);
    if (!(pivot > pivot_floor) || !std::isfinite(pivot)) {
      positive_definite = false;
      failed_variable = n - 1 - j;
      failed_pivot = pivot;
      break;
    }
    cholesky_(j, j) = std::sqrt(pivot);
    cholesky_.col(j).tail(n - j - 1) /= cholesky_(j, j);
  }
  if (!positive_definite) {
    solution.set_message(
        "not convex: the Hessian%s is not positive definite (Cholesky pivot %g at variable "
        "%d); for a positive semi-definite problem set hessian_regularization > 0",
        eps > 0 ? " plus regularization" : "", failed_pivot, failed_variable);
    return false;
  }
  // L̃⁻¹ row by row: row i is −L̃(i, 0:i) L̃⁻¹(0:i, 0:i) / L̃(i, i), one triangular
  // matrix-vector product per row (n calls, n³/6 multiply-adds).
  for (int i = 0; i < n; ++i) {
    const double inverse_diagonal = 1.0 / cholesky_(i, i);
    if (i > 0) {
      work_.head(i).noalias() = inverse_.topLeftCorner(i, i).triangularView<Eigen::Lower>().transpose() *
                                cholesky_.row(i).head(i).transpose();
      inverse_.row(i).head(i) = -inverse_diagonal * work_.head(i).transpose();
    }
    inverse_(i, i) = inverse_diagonal;
  }
  j_initial_.setZero();
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) j_initial_(i, j) = inverse_(n - 1 - j, n - 1 - i);
  }
  factored_regularization_ = eps;
  factor_valid_ = true;
  return true;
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
  auto fail = [&](QpStatus status) {
    solution.status = status;
    solution.invalidate();
    return status;
  };
  if (qp.hessian.rows() != n || qp.hessian.cols() != n || qp.eq_matrix.rows() != me ||
      qp.eq_matrix.cols() != n || qp.ineq_matrix.rows() != mi || qp.ineq_matrix.cols() != n ||
      qp.ineq_upper.size() != mi || qp.var_lower.size() != n || qp.var_upper.size() != n) {
    solution.set_message(
        "invalid input: inconsistent sizes (n = %d from the linear term; hessian %dx%d, "
        "eq_matrix %dx%d, ineq_matrix %dx%d, var bounds %d/%d)",
        n, int(qp.hessian.rows()), int(qp.hessian.cols()), int(qp.eq_matrix.rows()),
        int(qp.eq_matrix.cols()), int(qp.ineq_matrix.rows()), int(qp.ineq_matrix.cols()),
        int(qp.var_lower.size()), int(qp.var_upper.size()));
    return fail(QpStatus::kInvalidInput);
  }
  if (n != n_ || me != me_ || mi != mi_) reserve(n, me, mi);

  if (!qp.hessian.allFinite() || !qp.linear.allFinite() || !qp.eq_matrix.allFinite() ||
      !qp.eq_rhs.allFinite() || !qp.ineq_matrix.allFinite() ||
      !finite_or_nan_free(qp.ineq_lower) || !finite_or_nan_free(qp.ineq_upper) ||
      !finite_or_nan_free(qp.var_lower) || !finite_or_nan_free(qp.var_upper)) {
    solution.set_message("invalid input: the problem data contain NaN or infinite values "
                         "(only bounds may be infinite)");
    return fail(QpStatus::kInvalidInput);
  }
  const double tol = options_.feasibility_tolerance;
  for (int i = 0; i < n; ++i) {
    if (qp.var_lower[i] > qp.var_upper[i]) {
      solution.set_message("infeasible: variable %d has lower bound %g > upper bound %g", i,
                           qp.var_lower[i], qp.var_upper[i]);
      return fail(QpStatus::kInfeasible);
    }
  }
  ineq_norm_.noalias() = qp.ineq_matrix.rowwise().norm();
  for (int k = 0; k < mi; ++k) {
    if (qp.ineq_lower[k] > qp.ineq_upper[k]) {
      solution.set_message("infeasible: constraint row %d has lower bound %g > upper bound %g",
                           k, qp.ineq_lower[k], qp.ineq_upper[k]);
      return fail(QpStatus::kInfeasible);
    }
    if (ineq_norm_[k] == 0.0 && (qp.ineq_lower[k] > tol || qp.ineq_upper[k] < -tol)) {
      solution.set_message("infeasible: constraint row %d is all zeros but requires %g <= 0 <= %g",
                           k, qp.ineq_lower[k], qp.ineq_upper[k]);
      return fail(QpStatus::kInfeasible);
    }
  }

  if (!factor_hessian(qp, solution)) return fail(QpStatus::kNotConvex);

  // Unconstrained minimum x_free = −H⁻¹ g = −J₀ J₀ᵀ g.
  work_.noalias() = j_initial_.triangularView<Eigen::Lower>().transpose() * qp.linear;
  x_free_.noalias() = j_initial_.triangularView<Eigen::Lower>() * work_;
  x_free_ = -x_free_;
  j_ = j_initial_;
  for (int k = 0; k < n; ++k) top_[k] = k;
  q_ = 0;
  std::fill(state_.begin(), state_.end(), kInactive);
  for (int c = 0; c < me + mi; ++c) {
    const auto row = c < me ? qp.eq_matrix.row(c) : qp.ineq_matrix.row(c - me);
    int last = n - 1;
    while (last > 0 && row[last] == 0.0) --last;
    last_nonzero_[c] = last;
  }

  // Equalities first (never dropped; sparsest first), then the previous active inequalities.
  for (int i = 0; i < me; ++i) eq_order_[i] = i;
  std::sort(eq_order_.begin(), eq_order_.end(), [this](int a, int b) {
    return last_nonzero_[a] != last_nonzero_[b] ? last_nonzero_[a] < last_nonzero_[b] : a < b;
  });
  for (int i : eq_order_) {
    compute_d(qp, i, 1);
    if (!add_active(i, 1)) state_[i] = kDependentEquality;
  }
  if (options_.warm_start) {
    for (int k = 0; k < previous_count_; ++k) {
      const int c = previous_active_[k];
      const int side = previous_side_[k];
      if (!std::isfinite(rhs(qp, c, side))) continue;
      if (c < me + mi && ineq_norm_[c - me] == 0.0) continue;
      compute_d(qp, c, side);
      add_active(c, side);
    }
  }
  solve_on_active_set(qp);
  while (q_ > 0) {
    int worst = -1;
    double worst_u = 0.0;
    for (int j = 0; j < q_; ++j) {
      if (active_[j] >= me && u_[j] < worst_u) {
        worst_u = u_[j];
        worst = j;
      }
    }
    if (worst < 0) break;
    remove_active(worst);
    solve_on_active_set(qp);
  }
  for (int i = 0; i < me; ++i) {
    if (state_[i] != kDependentEquality) continue;
    const double residual = qp.eq_matrix.row(i).dot(x_) - qp.eq_rhs[i];
    if (std::abs(residual) > tol * std::max(1.0, qp.eq_matrix.row(i).norm())) {
      solution.set_message(
          "infeasible: equality row %d is linearly dependent on the other equalities but "
          "inconsistent with them (residual %g)",
          i, residual);
      return fail(QpStatus::kInfeasible);
    }
  }

  // Dual iterations: add the most violated constraint until none is violated.
  for (;;) {
    int p = -1, p_side = 0;
    double worst = 0.0;  // most negative normalized slack
    if (mi > 0) ineq_value_.noalias() = qp.ineq_matrix * x_;
    for (int k = 0; k < mi; ++k) {
      const int c = me + k;
      if (state_[c] != kInactive || ineq_norm_[k] == 0.0) continue;
      const double scale = 1.0 / std::max(1.0, ineq_norm_[k]);
      const double below = (ineq_value_[k] - qp.ineq_lower[k]) * scale;
      const double above = (qp.ineq_upper[k] - ineq_value_[k]) * scale;
      if (below < worst) { worst = below; p = c; p_side = 1; }
      if (above < worst) { worst = above; p = c; p_side = -1; }
    }
    for (int i = 0; i < n; ++i) {
      const int c = me + mi + i;
      if (state_[c] != kInactive) continue;
      const double below = x_[i] - qp.var_lower[i];
      const double above = qp.var_upper[i] - x_[i];
      if (below < worst) { worst = below; p = c; p_side = 1; }
      if (above < worst) { worst = above; p = c; p_side = -1; }
    }
    if (p < 0 || worst >= -tol) break;

    // Step towards satisfying p, dropping constraints whose multiplier reaches zero.
    double slack = normal_dot(qp, p, p_side, x_) - rhs(qp, p, p_side);
    double u_plus = 0.0;
    for (;;) {
      if (++solution.iterations > options_.max_iterations) {
        solution.set_message("max iterations: %d active-set changes without reaching the "
                             "optimum (options.max_iterations)",
                             options_.max_iterations);
        return fail(QpStatus::kMaxIterations);
      }
      const int q = q_;
      compute_d(qp, p, p_side);
      const double outside = d_.tail(n - q).squaredNorm();
      const double dep = options_.dependency_tolerance;
      const bool dependent = q >= n || outside == 0.0 || outside <= dep * dep * d_.squaredNorm();
      r_step_.head(q) = d_.head(q);
      r_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(r_step_.head(q));
      double t_partial = kInf;
      int drop = -1;
      for (int j = 0; j < q; ++j) {
        if (active_[j] < me || r_step_[j] <= 0.0) continue;
        const double t = u_[j] / r_step_[j];
        if (t < t_partial) {
          t_partial = t;
          drop = j;
        }
      }
      const double t_full = dependent ? kInf : -slack / outside;
      if (t_full == kInf && t_partial == kInf) {
        char what[96];
        describe(qp, p, p_side, what, sizeof what);
        solution.set_message(
            "infeasible: the %s is violated by %g and cannot be satisfied together with the "
            "%d active constraints",
            what, -slack, q);
        return fail(QpStatus::kInfeasible);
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
        break;
      }
      remove_active(drop);
    }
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
    const int c = active_[j];
    const int side = active_side_[j];
    if (c < me_) {
      solution.eq_dual[c] = -u_[j];
      continue;
    }
    if (c < me_ + mi_) {
      solution.ineq_dual[c - me_] = side > 0 ? -u_[j] : u_[j];
    } else {
      solution.var_dual[c - me_ - mi_] = side > 0 ? -u_[j] : u_[j];
    }
    previous_active_[previous_count_] = c;
    previous_side_[previous_count_] = static_cast<int8_t>(side);
    ++previous_count_;
  }
  solution.objective = qp.objective(x_);
  solution.status = QpStatus::kOptimal;
  solution.set_message("optimal: %d active constraints, %d iterations", q_,
                       solution.iterations);
  return solution.status;
}

}  // namespace robodyn::qp
