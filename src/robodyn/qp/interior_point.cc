// Homogeneous self-dual interior-point method; see interior_point.h for the equations and
// the references. Notation: n variables, m conic rows of which the first m₀ are equalities
// (s = 0, z free) and the others inequalities (s, z > 0); W = S Z⁻¹ is the diagonal scaling
// of the inequality rows.
#include "robodyn/qp/interior_point.h"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "robodyn/qp/conic_form.h"

namespace robodyn::qp {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
using Vector = Eigen::VectorXd;

double inf_norm(const Vector& v) { return v.size() ? v.lpNorm<Eigen::Infinity>() : 0.0; }

// The KKT matrix K = [P + δI, Aᵀ; A, −(W + δI)] (upper triangle), its LDLᵀ factorization,
// and solves with iterative refinement against K₀, the same matrix without δ.
class KktSystem {
 public:
  KktSystem(const ConicForm& f, double delta) : f_(f), delta_(delta) {
    const int n = f.n, m = f.m;
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(f.p_upper.nonZeros() + f.a.nonZeros() + n + m);
    for (int j = 0; j < n; ++j) {
      for (SparseMatrix::InnerIterator it(f.p_upper, j); it; ++it) t.emplace_back(it.row(), j, it.value());
      t.emplace_back(j, j, 0.0);
      for (SparseMatrix::InnerIterator it(f.a, j); it; ++it) t.emplace_back(j, n + it.row(), it.value());
    }
    for (int k = 0; k < m; ++k) t.emplace_back(n + k, n + k, 0.0);
    exact_.resize(n + m, n + m);
    exact_.setFromTriplets(t.begin(), t.end());  // duplicates summed: P's diagonal kept
    exact_.makeCompressed();
    diagonal_.resize(n + m);
    base_diagonal_.resize(n + m);
    for (int j = 0; j < n + m; ++j) {  // upper triangle, sorted rows: the diagonal is last
      diagonal_[j] = exact_.outerIndexPtr()[j + 1] - 1;
      base_diagonal_[j] = exact_.valuePtr()[diagonal_[j]];
    }
    regularized_ = exact_;
    ldlt_.analyzePattern(regularized_);
  }

  // Sets W (inequality rows; 0 on equalities) and factors. The regularization starts at δ
  // and grows by 100× (up to 1e-4) while the factorization breaks down or its pivots lose
  // the signs of a quasi-definite matrix (positive on x, negative on z): near the solution
  // W spans many orders of magnitude and cancellation can swamp a tiny δ. The iterative
  // refinement against the unregularized matrix removes δ's effect on the solves. False
  // when no δ works.
  bool factor(const Vector& w) {
    const int n = f_.n;
    for (double delta = delta_; delta <= 1e-4; delta *= 100.0) {
      for (int j = 0; j < n + f_.m; ++j) {
        const double exact = j < n ? base_diagonal_[j] : -w[j - n];
        exact_.valuePtr()[diagonal_[j]] = exact;
        regularized_.valuePtr()[diagonal_[j]] = exact + (j < n ? delta : -delta);
      }
      ldlt_.factorize(regularized_);
      if (ldlt_.info() == Eigen::Success && quasi_definite()) return true;
    }
    return false;
  }

  bool quasi_definite() const {
    const Vector& d = ldlt_.vectorD();
    const auto& original = ldlt_.permutationPinv().indices();
    for (Eigen::Index k = 0; k < d.size(); ++k) {
      const bool x_row = original[k] < f_.n;
      if (!std::isfinite(d[k]) || (x_row ? !(d[k] > 0) : !(d[k] < 0))) return false;
    }
    return true;
  }

  // Solves K₀ v = rhs: the regularized solve, refined while the residual shrinks.
  void solve(const Vector& rhs, Vector& v, int steps) {
    v = ldlt_.solve(rhs);
    const double target = 1e-14 * (1.0 + inf_norm(rhs));
    double previous = kInf;
    for (int k = 0; k < steps; ++k) {
      residual_ = rhs - exact_.selfadjointView<Eigen::Upper>() * v;
      const double size = inf_norm(residual_);
      if (!(size > target) || !(size < 0.5 * previous)) break;
      previous = size;
      v += ldlt_.solve(residual_);
    }
  }

 private:
  const ConicForm& f_;
  double delta_;
  SparseMatrix exact_, regularized_;
  std::vector<int> diagonal_;
  Vector base_diagonal_, residual_;
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Upper, Eigen::AMDOrdering<int>> ldlt_;
};

// One search direction of the embedding.
struct Direction {
  Vector x, z, s;
  double tau = 0, kappa = 0;
};

class HomogeneousIpm {
 public:
  HomogeneousIpm(const ConicForm& f, const InteriorPointOptions& o)
      : f_(f), o_(o), kkt_(f, o.static_regularization) {}

  QpStatus run(QpSolution& out, double& primal, double& dual, double& gap);

 private:
  bool inequality(int k) const { return k >= f_.m_zero; }
  Vector p_times(const Vector& v) const { return f_.p_upper.selfadjointView<Eigen::Upper>() * v; }
  bool initialize();
  void residuals();
  QpStatus check_termination(double& primal, double& dual, double& gap);
  void direction(double eta, const Vector& rs, double rk, Direction& d);
  double step_length(const Direction& d) const;
  void write_solution(QpSolution& out) const;
  void write_primal_certificate(QpSolution& out) const;
  void write_dual_certificate(QpSolution& out) const;

  const ConicForm& f_;
  const InteriorPointOptions& o_;
  KktSystem kkt_;
  Vector x_, z_, s_;
  double tau_ = 1, kappa_ = 1;
  Vector px_, r1_, r2_;  // P x, P x + Aᵀz + qτ, A x + s − bτ
  double r3_ = 0, mu_ = 0;
  Vector x2_, z2_;       // K [x₂; z₂] = [−q; b]
  Vector rhs_, sol_;
  int iterations_ = 0;
};

// A least-squares start (K with W = I), shifted into the interior (as in CVXOPT).
bool HomogeneousIpm::initialize() {
  const int n = f_.n, m = f_.m;
  Vector w = Vector::Ones(m);
  w.head(f_.m_zero).setZero();
  if (!kkt_.factor(w)) return false;
  rhs_.resize(n + m);
  rhs_ << -f_.q, f_.b;
  kkt_.solve(rhs_, sol_, o_.refinement_steps);
  x_ = sol_.head(n);
  const Vector slack = f_.b - f_.a * x_;
  s_.setZero(m);
  z_ = -slack;
  z_.head(f_.m_zero) = sol_.tail(m).head(f_.m_zero);
  const int mi = m - f_.m_zero;
  if (mi > 0) {
    auto shift = [](auto v) {
      const double lowest = v.minCoeff();
      if (lowest < 1.0) v.array() += 1.0 - lowest;
    };
    s_.tail(mi) = slack.tail(mi);
    shift(s_.tail(mi));
    shift(z_.tail(mi));
  }
  tau_ = kappa_ = 1.0;
  return x_.allFinite() && z_.allFinite();
}

void HomogeneousIpm::residuals() {
  px_ = p_times(x_);
  r1_ = px_ + f_.a.transpose() * z_ + tau_ * f_.q;
  r2_ = f_.a * x_ + s_ - tau_ * f_.b;
  r3_ = f_.q.dot(x_) + f_.b.dot(z_) + x_.dot(px_) / tau_ + kappa_;
  const int mi = f_.m - f_.m_zero;
  mu_ = (s_.tail(mi).dot(z_.tail(mi)) + tau_ * kappa_) / (mi + 1);
}

// The stopping rule of interior_point.h and the two certificate tests, all measured in the
// unscaled problem (see conic_form.h for the maps: x = D x̂, conic duals R ẑ / c).
QpStatus HomogeneousIpm::check_termination(double& primal, double& dual, double& gap) {
  const Vector ax = f_.a * x_;
  const Vector atz = f_.a.transpose() * z_;
  // Primal: (Âx̂ + ŝ − b̂τ) / (R τ).
  const Vector rinv = f_.r.cwiseInverse();
  const double p_res = inf_norm(rinv.cwiseProduct(r2_)) / tau_;
  const double p_size = std::max({inf_norm(rinv.cwiseProduct(ax)), inf_norm(rinv.cwiseProduct(s_)),
                                  tau_ * inf_norm(rinv.cwiseProduct(f_.b))}) / tau_;
  // Dual: (P̂x̂ + q̂τ + Âᵀẑ) / (c D τ).
  const Vector dinv = (f_.c * f_.d).cwiseInverse();
  const double d_res = inf_norm(dinv.cwiseProduct(r1_)) / tau_;
  const double d_size = std::max({inf_norm(dinv.cwiseProduct(px_)), tau_ * inf_norm(dinv.cwiseProduct(f_.q)),
                                  inf_norm(dinv.cwiseProduct(atz))}) / tau_;
  const double xpx = x_.dot(px_) / (tau_ * tau_);
  const double f_primal = (0.5 * xpx + f_.q.dot(x_) / tau_) / f_.c;
  const double f_dual = (-0.5 * xpx - f_.b.dot(z_) / tau_) / f_.c;
  primal = p_res / (1.0 + p_size);
  dual = d_res / (1.0 + d_size);
  gap = std::abs(f_primal - f_dual) / (1.0 + std::max(std::abs(f_primal), std::abs(f_dual)));
  const double eps = o_.tolerance;
  if (primal <= eps && dual <= eps && gap <= eps) return QpStatus::kOptimal;
  // Primal infeasibility: y = R ẑ with bᵀy = b̂ᵀẑ < 0 and ‖Aᵀy‖ = ‖Âᵀẑ / D‖ ≈ 0.
  const double btz = f_.b.dot(z_);
  if (btz < 0) {
    const double combination = inf_norm(f_.d.cwiseInverse().cwiseProduct(atz)) / -btz;
    if (combination <= o_.infeasibility_tolerance) return QpStatus::kInfeasible;
  }
  // Dual infeasibility: d = D x̂ with gᵀd = q̂ᵀx̂ / c < 0, Hd = P̂x̂ / (cD) ≈ 0, Ad ∈ −K.
  const double qtx = f_.q.dot(x_) / f_.c;
  if (qtx < 0) {
    double r = inf_norm(dinv.cwiseProduct(px_));
    const Vector row = rinv.cwiseProduct(ax);
    for (int k = 0; k < f_.m; ++k) r = std::max(r, inequality(k) ? std::max(row[k], 0.0) : std::abs(row[k]));
    if (r / -qtx <= o_.infeasibility_tolerance) return QpStatus::kUnbounded;
  }
  return QpStatus::kNotSolved;
}

// The Newton direction for residual weight η and complementarity targets: Z ds + S dz = −rs,
// κ dτ + τ dκ = −rk, the residual equations scaled by η. Two KKT solves give dx, dz for a
// given dτ; the third equation fixes dτ (its coefficient is negative: −(x₂−ξ)ᵀP(x₂−ξ) −
// z₂ᵀW z₂ − κ/τ, so it never vanishes).
void HomogeneousIpm::direction(double eta, const Vector& rs, double rk, Direction& d) {
  const int n = f_.n, m = f_.m, m0 = f_.m_zero;
  rhs_.resize(n + m);
  rhs_.head(n) = -eta * r1_;
  rhs_.tail(m) = -eta * r2_;
  for (int k = m0; k < m; ++k) rhs_[n + k] += rs[k] / z_[k];
  kkt_.solve(rhs_, sol_, o_.refinement_steps);
  const Vector xi_p = px_ / tau_;  // P ξ, ξ = x / τ
  const Vector gradient = f_.q + 2.0 * xi_p;
  const double xi_p_xi = x_.dot(xi_p) / tau_;
  const double numerator = -eta * r3_ + rk / tau_ - gradient.dot(sol_.head(n)) - f_.b.dot(sol_.tail(m));
  const double denominator = gradient.dot(x2_) + f_.b.dot(z2_) - xi_p_xi - kappa_ / tau_;
  d.tau = numerator / denominator;
  d.x = sol_.head(n) + d.tau * x2_;
  d.z = sol_.tail(m) + d.tau * z2_;
  d.s.setZero(m);
  for (int k = m0; k < m; ++k) d.s[k] = -(rs[k] + s_[k] * d.z[k]) / z_[k];
  d.kappa = -(rk + kappa_ * d.tau) / tau_;
}

// The largest α ≤ 1 keeping s, z (inequality rows), τ and κ non-negative.
double HomogeneousIpm::step_length(const Direction& d) const {
  double alpha = 1.0;
  for (int k = f_.m_zero; k < f_.m; ++k) {
    if (d.s[k] < 0) alpha = std::min(alpha, -s_[k] / d.s[k]);
    if (d.z[k] < 0) alpha = std::min(alpha, -z_[k] / d.z[k]);
  }
  if (d.tau < 0) alpha = std::min(alpha, -tau_ / d.tau);
  if (d.kappa < 0) alpha = std::min(alpha, -kappa_ / d.kappa);
  return alpha;
}

QpStatus HomogeneousIpm::run(QpSolution& out, double& primal, double& dual, double& gap) {
  const int n = f_.n, m = f_.m, m0 = f_.m_zero;
  if (!initialize()) return QpStatus::kNumericalError;
  Direction affine, combined;
  Vector rs(m), w(m);
  int stalls = 0;
  for (iterations_ = 0;; ++iterations_) {
    residuals();
    const QpStatus status = check_termination(primal, dual, gap);
    out.iterations = iterations_;
    if (status == QpStatus::kOptimal) {
      write_solution(out);
      return status;
    }
    if (status == QpStatus::kInfeasible) {
      write_primal_certificate(out);
      return status;
    }
    if (status == QpStatus::kUnbounded) {
      write_dual_certificate(out);
      return status;
    }
    if (iterations_ >= o_.max_iterations) return QpStatus::kMaxIterations;
    w.head(m0).setZero();
    for (int k = m0; k < m; ++k) w[k] = s_[k] / z_[k];
    if (!kkt_.factor(w)) return QpStatus::kNumericalError;
    rhs_.resize(n + m);
    rhs_ << -f_.q, f_.b;
    kkt_.solve(rhs_, sol_, o_.refinement_steps);
    x2_ = sol_.head(n);
    z2_ = sol_.tail(m);
    // Predictor: the affine-scaling direction (σ = 0).
    rs.setZero();
    for (int k = m0; k < m; ++k) rs[k] = s_[k] * z_[k];
    direction(1.0, rs, tau_ * kappa_, affine);
    const double alpha_affine = step_length(affine);
    const double sigma = std::clamp(std::pow(1.0 - alpha_affine, 3), 0.0, 1.0);
    // Corrector: centring towards σμ plus Mehrotra's second-order term.
    for (int k = m0; k < m; ++k) rs[k] = s_[k] * z_[k] + affine.s[k] * affine.z[k] - sigma * mu_;
    const double rk = tau_ * kappa_ + affine.tau * affine.kappa - sigma * mu_;
    direction(1.0 - sigma, rs, rk, combined);
    const double alpha = std::min(1.0, 0.99 * step_length(combined));
    if (!combined.x.allFinite() || !combined.z.allFinite() || !std::isfinite(combined.tau)) {
      return QpStatus::kNumericalError;
    }
    stalls = alpha < 1e-8 ? stalls + 1 : 0;
    if (stalls >= 5) return QpStatus::kNumericalError;
    x_ += alpha * combined.x;
    z_ += alpha * combined.z;
    s_ += alpha * combined.s;
    tau_ += alpha * combined.tau;
    kappa_ += alpha * combined.kappa;
    // Keep the embedding's scale bounded: it is homogeneous, so any positive multiple of
    // (x, z, s, τ, κ) is the same point.
    const double size = std::max({tau_, kappa_, inf_norm(x_), inf_norm(z_), 1.0});
    if (size > 1e6) {
      x_ /= size; z_ /= size; s_ /= size; tau_ /= size; kappa_ /= size;
    }
  }
}

void HomogeneousIpm::write_solution(QpSolution& out) const {
  out.x = f_.d.cwiseProduct(x_) / tau_;
  out.eq_dual.setZero();
  out.ineq_dual.setZero();
  out.var_dual.setZero();
  f_.add_duals(f_.r.cwiseProduct(z_) / (f_.c * tau_), out);
}

void HomogeneousIpm::write_primal_certificate(QpSolution& out) const {
  out.x.setConstant(std::numeric_limits<double>::quiet_NaN());
  out.eq_dual.setZero();
  out.ineq_dual.setZero();
  out.var_dual.setZero();
  Vector y = f_.r.cwiseProduct(z_);
  for (int k = f_.m_zero; k < f_.m; ++k) y[k] = std::max(y[k], 0.0);  // z ∈ K* exactly
  f_.add_duals(y / std::max(inf_norm(y), 1e-300), out);
}

void HomogeneousIpm::write_dual_certificate(QpSolution& out) const {
  out.invalidate();
  const Vector ray = f_.d.cwiseProduct(x_);
  out.x = ray / std::max(inf_norm(ray), 1e-300);
}
}  // namespace

InteriorPointSolver::InteriorPointSolver(InteriorPointOptions options) : options_(options) {}
InteriorPointSolver::~InteriorPointSolver() = default;

void InteriorPointSolver::reserve(int, int, int) {}

QpStatus InteriorPointSolver::solve(const DenseQp& qp, QpSolution& solution) {
  return solve(to_sparse(qp), solution);
}

namespace {
// Sizes, NaN and infinite data, crossed bounds: "" when the problem may be solved.
QpStatus check_sparse_input(const SparseQp& qp, QpSolution& s) {
  const int n = qp.num_variables(), me = qp.num_equalities(), mi = qp.num_inequalities();
  if (qp.hessian.rows() != n || qp.hessian.cols() != n || qp.eq_matrix.rows() != me ||
      qp.eq_matrix.cols() != n || qp.ineq_matrix.rows() != mi || qp.ineq_matrix.cols() != n ||
      qp.ineq_upper.size() != mi || qp.var_lower.size() != n || qp.var_upper.size() != n) {
    s.set_message("invalid input: inconsistent sizes (n = %d from the linear term; hessian %dx%d, "
                  "eq_matrix %dx%d, ineq_matrix %dx%d, var bounds %d/%d)",
                  n, int(qp.hessian.rows()), int(qp.hessian.cols()), int(qp.eq_matrix.rows()),
                  int(qp.eq_matrix.cols()), int(qp.ineq_matrix.rows()), int(qp.ineq_matrix.cols()),
                  int(qp.var_lower.size()), int(qp.var_upper.size()));
    return QpStatus::kInvalidInput;
  }
  auto finite_values = [](const SparseMatrix& m) {
    return Eigen::Map<const Vector>(m.valuePtr(), m.nonZeros()).allFinite();
  };
  auto bounds_ok = [](const Vector& lower, const Vector& upper) {
    for (Eigen::Index i = 0; i < lower.size(); ++i) {
      if (std::isnan(lower[i]) || std::isnan(upper[i]) || lower[i] == kInf || upper[i] == -kInf) return false;
    }
    return true;
  };
  if (!finite_values(qp.hessian) || !finite_values(qp.eq_matrix) || !finite_values(qp.ineq_matrix) ||
      !qp.linear.allFinite() || !qp.eq_rhs.allFinite() || !bounds_ok(qp.ineq_lower, qp.ineq_upper) ||
      !bounds_ok(qp.var_lower, qp.var_upper)) {
    s.set_message("invalid input: the problem data contain NaN or infinite values "
                  "(only bounds may be infinite: lower = -inf, upper = +inf)");
    return QpStatus::kInvalidInput;
  }
  for (int i = 0; i < n; ++i) {
    if (qp.var_lower[i] > qp.var_upper[i]) {
      s.set_message("infeasible: variable %d has lower bound %g > upper bound %g", i,
                    qp.var_lower[i], qp.var_upper[i]);
      return QpStatus::kInfeasible;
    }
  }
  for (int k = 0; k < mi; ++k) {
    if (qp.ineq_lower[k] > qp.ineq_upper[k]) {
      s.set_message("infeasible: constraint row %d has lower bound %g > upper bound %g", k,
                    qp.ineq_lower[k], qp.ineq_upper[k]);
      return QpStatus::kInfeasible;
    }
  }
  return QpStatus::kOptimal;
}

// P̂ = cDHD has the inertia of H (Sylvester), so H is positive semi-definite (to within
// 1e-8 of its largest entry) exactly when P̂ + δI, δ = 1e-8·max|P̂|, has an LDLᵀ
// factorization with a positive D. Returns false with a message otherwise.
bool hessian_is_convex(const ConicForm& f, QpSolution& s) {
  if (f.p_upper.nonZeros() == 0) return true;
  const double largest = Eigen::Map<const Vector>(f.p_upper.valuePtr(), f.p_upper.nonZeros()).lpNorm<Eigen::Infinity>();
  SparseMatrix shifted = f.p_upper;
  SparseMatrix identity(f.n, f.n);
  identity.setIdentity();
  shifted += (1e-8 * largest) * identity;
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Upper, Eigen::AMDOrdering<int>> ldlt(shifted);
  const Vector& d = ldlt.vectorD();
  int worst = -1;
  for (int k = 0; k < d.size(); ++k) {
    if (!(d[k] > 0) && (worst < 0 || d[k] < d[worst])) worst = k;
  }
  if (ldlt.info() == Eigen::Success && worst < 0) return true;
  const int variable = worst >= 0 ? ldlt.permutationPinv().indices()[worst] : -1;
  s.set_message("not convex: the Hessian has a negative eigenvalue (LDL^T pivot %g at variable "
                "%d, relative to its largest entry); only convex QPs are solved",
                worst >= 0 ? d[worst] / largest : 0.0, variable);
  return false;
}
}  // namespace

QpStatus InteriorPointSolver::solve(const SparseQp& qp, QpSolution& solution) {
  const int n = qp.num_variables(), me = qp.num_equalities(), mi = qp.num_inequalities();
  solution.resize(n, me, mi);
  solution.iterations = 0;
  primal_residual_ = dual_residual_ = duality_gap_ = std::numeric_limits<double>::quiet_NaN();
  auto fail = [&](QpStatus status) {
    solution.status = status;
    solution.invalidate();
    return status;
  };
  QpStatus status = check_sparse_input(qp, solution);
  if (status != QpStatus::kOptimal) return fail(status);
  const ConicForm form = ConicForm::build(qp, options_.ruiz_iterations);
  if (!hessian_is_convex(form, solution)) return fail(QpStatus::kNotConvex);
  HomogeneousIpm ipm(form, options_);
  status = ipm.run(solution, primal_residual_, dual_residual_, duality_gap_);
  solution.status = status;
  switch (status) {
    case QpStatus::kOptimal:
      solution.objective = qp.objective(solution.x);
      solution.set_message("optimal: %d interior-point iterations (relative residuals: primal %.1e, "
                           "dual %.1e, gap %.1e)",
                           solution.iterations, primal_residual_, dual_residual_, duality_gap_);
      return status;
    case QpStatus::kInfeasible:
      solution.objective = std::numeric_limits<double>::quiet_NaN();
      solution.set_message("primal infeasible: certified by a Farkas ray y in the duals "
                           "(A^T y = 0 with a negative support), after %d iterations",
                           solution.iterations);
      return status;
    case QpStatus::kUnbounded:
      solution.set_message("dual infeasible (unbounded): certified by a ray d in x (Hd = 0, "
                           "Ad in the recession cone, g^T d < 0), after %d iterations",
                           solution.iterations);
      return status;
    case QpStatus::kMaxIterations:
      solution.set_message("max iterations: %d interior-point iterations without convergence "
                           "(relative residuals: primal %.1e, dual %.1e, gap %.1e)",
                           options_.max_iterations, primal_residual_, dual_residual_, duality_gap_);
      return fail(status);
    default:
      solution.set_message("numerical error: the KKT system became too ill-conditioned after %d "
                           "iterations (relative residuals: primal %.1e, dual %.1e, gap %.1e)",
                           solution.iterations, primal_residual_, dual_residual_, duality_gap_);
      return fail(QpStatus::kNumericalError);
  }
}

}  // namespace robodyn::qp
