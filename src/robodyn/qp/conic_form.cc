#include "robodyn/qp/conic_form.h"

#include <algorithm>
#include <cmath>

namespace robodyn::qp {
namespace {
bool finite_bound(double v) { return std::abs(v) < kInfiniteBound; }

// 1/√norm, limited so that empty or huge rows and columns cannot blow the scaling up.
double equilibrating_factor(double norm) {
  if (!(norm > 0)) return 1.0;
  return std::clamp(1.0 / std::sqrt(norm), 1e-4, 1e4);
}

void column_max_abs(const SparseMatrix& m, Eigen::VectorXd& out) {
  for (int j = 0; j < m.outerSize(); ++j) {
    for (SparseMatrix::InnerIterator it(m, j); it; ++it) out[j] = std::max(out[j], std::abs(it.value()));
  }
}
void row_max_abs(const SparseMatrix& m, Eigen::VectorXd& out) {
  for (int j = 0; j < m.outerSize(); ++j) {
    for (SparseMatrix::InnerIterator it(m, j); it; ++it) {
      out[it.row()] = std::max(out[it.row()], std::abs(it.value()));
    }
  }
}

// The general rows (equalities, then inequalities) as one matrix, and H as a full
// symmetric matrix: the data Ruiz equilibration works on.
struct Scaled {
  SparseMatrix h;     // full symmetric
  SparseMatrix rows;  // [A_eq; A]
  Eigen::VectorXd g;
  Eigen::VectorXd d, r;  // accumulated scaling (n), (me + mi)
  double c = 1.0;
};

Scaled equilibrate(const SparseQp& qp, int iterations) {
  const int n = qp.num_variables();
  const int me = qp.num_equalities(), mi = qp.num_inequalities();
  Scaled s;
  const SparseMatrix lower = qp.hessian.triangularView<Eigen::Lower>();
  const SparseMatrix strict = qp.hessian.triangularView<Eigen::StrictlyLower>();
  s.h = lower + SparseMatrix(strict.transpose());
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(qp.eq_matrix.nonZeros() + qp.ineq_matrix.nonZeros());
  for (int j = 0; j < n; ++j) {
    for (SparseMatrix::InnerIterator it(qp.eq_matrix, j); it; ++it) t.emplace_back(it.row(), j, it.value());
    for (SparseMatrix::InnerIterator it(qp.ineq_matrix, j); it; ++it) t.emplace_back(me + it.row(), j, it.value());
  }
  s.rows.resize(me + mi, n);
  s.rows.setFromTriplets(t.begin(), t.end());
  s.g = qp.linear;
  s.d.setOnes(n);
  s.r.setOnes(me + mi);
  Eigen::VectorXd col(n), row(me + mi);
  for (int k = 0; k < iterations; ++k) {
    col.setZero();
    row.setZero();
    column_max_abs(s.h, col);
    column_max_abs(s.rows, col);
    row_max_abs(s.rows, row);
    const Eigen::VectorXd dk = col.unaryExpr(&equilibrating_factor);
    const Eigen::VectorXd rk = row.unaryExpr(&equilibrating_factor);
    s.h = dk.asDiagonal() * s.h * dk.asDiagonal();
    s.rows = rk.asDiagonal() * s.rows * dk.asDiagonal();
    s.g = dk.cwiseProduct(s.g);
    s.d = s.d.cwiseProduct(dk);
    s.r = s.r.cwiseProduct(rk);
  }
  // Objective scaling: bring the larger of the mean column norm of H and ‖g‖∞ to 1.
  col.setZero();
  column_max_abs(s.h, col);
  const double size = std::max(n > 0 ? col.mean() : 0.0, s.g.lpNorm<Eigen::Infinity>());
  s.c = size > 0 ? std::clamp(1.0 / size, 1e-4, 1e4) : 1.0;
  s.h *= s.c;
  s.g *= s.c;
  return s;
}
}  // namespace

ConicForm ConicForm::build(const SparseQp& qp, int ruiz_iterations) {
  const int n = qp.num_variables();
  const int me = qp.num_equalities(), mi = qp.num_inequalities();
  const Scaled s = equilibrate(qp, ruiz_iterations);
  ConicForm f;
  f.n = n;
  f.d = s.d;
  f.c = s.c;
  f.q = s.g;
  f.p_upper = s.h.triangularView<Eigen::Upper>();
  // Conic rows: zero cone first, then the non-negative orthant.
  struct RowSpec { Origin origin; int index; double sign, rhs, scale; };
  std::vector<RowSpec> zero, nonneg;
  for (int i = 0; i < me; ++i) zero.push_back({Origin::kEquality, i, 1.0, qp.eq_rhs[i], s.r[i]});
  for (int k = 0; k < mi; ++k) {
    const double l = qp.ineq_lower[k], u = qp.ineq_upper[k], rk = s.r[me + k];
    if (finite_bound(l) && l == u) {
      zero.push_back({Origin::kRowFixed, k, 1.0, u, rk});
      continue;
    }
    if (finite_bound(u)) nonneg.push_back({Origin::kRowUpper, k, 1.0, u, rk});
    if (finite_bound(l)) nonneg.push_back({Origin::kRowLower, k, -1.0, -l, rk});
  }
  for (int j = 0; j < n; ++j) {  // x̂_j = x_j / D_j, so the row e_j has scale 1/D_j
    const double l = qp.var_lower[j], u = qp.var_upper[j], rj = 1.0 / s.d[j];
    if (finite_bound(l) && l == u) {
      zero.push_back({Origin::kVarFixed, j, 1.0, u, rj});
      continue;
    }
    if (finite_bound(u)) nonneg.push_back({Origin::kVarUpper, j, 1.0, u, rj});
    if (finite_bound(l)) nonneg.push_back({Origin::kVarLower, j, -1.0, -l, rj});
  }
  f.m_zero = static_cast<int>(zero.size());
  zero.insert(zero.end(), nonneg.begin(), nonneg.end());
  f.m = static_cast<int>(zero.size());
  f.b.resize(f.m);
  f.r.resize(f.m);
  f.origin.resize(f.m);
  f.index.resize(f.m);
  // Row k of Â: sign · (scaled general row) for rows, sign · e_j for variable bounds.
  const SparseMatrix rows_by_row = SparseMatrix(s.rows.transpose());  // column i = row i
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(s.rows.nonZeros() * 2 + n * 2);
  for (int k = 0; k < f.m; ++k) {
    const RowSpec& spec = zero[k];
    f.origin[k] = spec.origin;
    f.index[k] = spec.index;
    f.r[k] = spec.scale;
    f.b[k] = spec.scale * spec.rhs;  // rhs is already signed (−l for a lower bound)
    const bool variable = spec.origin == Origin::kVarUpper || spec.origin == Origin::kVarLower ||
                          spec.origin == Origin::kVarFixed;
    if (variable) {
      t.emplace_back(k, spec.index, spec.sign);
      continue;
    }
    const int general = spec.origin == Origin::kEquality ? spec.index : me + spec.index;
    for (SparseMatrix::InnerIterator it(rows_by_row, general); it; ++it) {
      t.emplace_back(k, it.row(), spec.sign * it.value());
    }
  }
  f.a.resize(f.m, n);
  f.a.setFromTriplets(t.begin(), t.end());
  return f;
}

void ConicForm::add_duals(const Eigen::VectorXd& w, QpSolution& s) const {
  for (int k = 0; k < m; ++k) {
    const int i = index[k];
    switch (origin[k]) {
      case Origin::kEquality: s.eq_dual[i] += w[k]; break;
      case Origin::kRowUpper:
      case Origin::kRowFixed: s.ineq_dual[i] += w[k]; break;
      case Origin::kRowLower: s.ineq_dual[i] -= w[k]; break;
      case Origin::kVarUpper:
      case Origin::kVarFixed: s.var_dual[i] += w[k]; break;
      case Origin::kVarLower: s.var_dual[i] -= w[k]; break;
    }
  }
}

}  // namespace robodyn::qp
