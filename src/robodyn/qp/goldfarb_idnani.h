// Dense dual active-set QP solver of Goldfarb and Idnani.
//
// Reference: D. Goldfarb and A. Idnani, "A numerically stable dual method for solving
// strictly convex quadratic programs", Mathematical Programming 27 (1983) 1–33.
//
// Solves the DenseQp of dense_qp.h (equalities, two-sided general constraints and native
// variable bounds). Starting from the unconstrained minimum, the dual method adds the most
// violated constraint at each step while keeping the multipliers of the active set
// non-negative (dropping a constraint when a multiplier reaches zero), so every iterate is
// the minimum of the objective on its active set. The factors are
//   H = U Uᵀ (U upper triangular: the Cholesky factor of H with its variable order
//   reversed; once per solve, skipped when H is bitwise unchanged),
//   U⁻¹ N = Q [R; 0] for the active normals N, kept as J = U⁻ᵀ Q and the upper-triangular R,
// and both are updated with Givens rotations when a constraint enters or leaves: O(n²) at
// most per change and no refactorization. Taking U upper (rather than the paper's lower L)
// makes the initial J lower triangular, so Jᵀn is zero below the last non-zero of n: a
// constraint on the first variables (a bound, a sparse row) needs only a few rotations, and
// each rotation only touches the rows of J below its columns' first non-zero (tracked per
// column). Equalities are added sparsest first. A bound's normal is a unit vector, so its
// product with J is a row of J.
//
// Hot start: the previous solve's active inequalities are added to the equalities, the
// equality-constrained minimum on that set is computed directly from the factors, and
// constraints with negative multipliers are dropped until the pair is dual feasible; the
// dual iterations then continue from there (usually for 0–2 changes when the data drift
// slowly, as in a control loop).
//
// All storage is allocated by reserve(); solve() allocates nothing.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "robodyn/qp/qp_solver.h"

namespace robodyn::qp {

struct GoldfarbIdnaniOptions {
  /// A constraint counts as satisfied when its violation is at most this times
  /// max(1, ‖row‖) (units of the constraint; bounds have ‖row‖ = 1).
  double feasibility_tolerance = 1e-10;
  /// A new constraint is linearly dependent on the active set when the part of its normal
  /// outside the active span, measured in the H⁻¹ metric, is below this fraction of the whole.
  double dependency_tolerance = 1e-10;
  /// ε added to the diagonal of H before factoring; makes PSD problems strictly convex (the
  /// solution then moves by O(ε‖x‖)). 0 requires H positive definite.
  double hessian_regularization = 0;
  /// With regularization: the problem is reported unbounded when the regularization term
  /// ε‖x‖∞ exceeds this times (1 + ‖g‖∞), i.e. when it and not H bounds the solution.
  double unbounded_tolerance = 1e-6;
  /// Limit on active-set changes (additions plus removals) in one solve.
  int max_iterations = 10000;
  /// Start from the previous solve's active set.
  bool warm_start = true;
};

class GoldfarbIdnaniSolver final : public QpSolver {
 public:
  explicit GoldfarbIdnaniSolver(GoldfarbIdnaniOptions options = {});

  void reserve(int n, int me, int mi) override;
  QpStatus solve(const DenseQp& qp, QpSolution& solution) override;
  void forget_warm_start() override;
  std::string_view name() const override { return "goldfarb-idnani"; }

  const GoldfarbIdnaniOptions& options() const { return options_; }
  void set_options(const GoldfarbIdnaniOptions& options);

  /// Whether the last solve reused the previous Cholesky factor (H unchanged).
  bool reused_factorization() const { return reused_factorization_; }
  /// Number of constraints (equalities included) active at the last solution.
  int active_set_size() const { return q_; }

 private:
  // Constraints are numbered by one id: [0, me) equalities, [me, me+mi) general rows,
  // [me+mi, me+mi+n) variable bounds. A side of +1 means "row·x ≥ lower" (and "row·x = rhs"
  // for equalities), −1 "row·x ≤ upper". ConstraintRef is the decoded form: ids are decoded
  // in ref() only.
  struct ConstraintRef {
    enum class Kind : int8_t { kEquality, kGeneralRow, kBound };
    Kind kind;
    int index;  // row of eq_matrix / ineq_matrix, or the variable
    int side;   // +1 lower (or equality), −1 upper
  };
  ConstraintRef ref(int id, int side) const;

  QpStatus check_input(const DenseQp& qp, QpSolution& solution);
  bool factor_hessian(const DenseQp& qp, QpSolution& solution);
  void start_from_unconstrained_minimum(const DenseQp& qp);
  QpStatus add_equalities(const DenseQp& qp, QpSolution& solution);
  void hot_start(const DenseQp& qp);
  bool most_violated(const DenseQp& qp, int& id, int& side);
  QpStatus satisfy(const DenseQp& qp, int p, int p_side, QpSolution& solution);

  double normal_dot(const DenseQp& qp, const ConstraintRef& c, const Eigen::VectorXd& v) const;
  double rhs(const DenseQp& qp, const ConstraintRef& c) const;
  void compute_d(const DenseQp& qp, const ConstraintRef& c);
  double outside_active_span() const;
  bool is_dependent(double outside) const;
  bool add_active(int id, int side);
  void remove_active(int position);
  void solve_on_active_set(const DenseQp& qp);
  void describe(const ConstraintRef& c, char* out, int size) const;
  void add_to_dual(const ConstraintRef& c, double multiplier, QpSolution& solution) const;
  QpStatus infeasible_with_certificate(const DenseQp& qp, int p, int p_side, double slack,
                                       QpSolution& solution);
  QpStatus finish(const DenseQp& qp, QpSolution& solution);

  GoldfarbIdnaniOptions options_;
  int n_ = -1, me_ = -1, mi_ = -1;

  Eigen::MatrixXd factored_hessian_;  // H of the last factorization (n×n), to detect reuse
  Eigen::MatrixXd cholesky_;          // L̃ of P(H + εI)P = L̃ L̃ᵀ, P the order reversal (n×n)
  Eigen::MatrixXd inverse_;           // L̃⁻¹ (n×n, lower triangle)
  Eigen::MatrixXd j_initial_;         // U⁻ᵀ = P L̃⁻ᵀ P, lower triangular (n×n)
  bool factor_valid_ = false;
  bool reused_factorization_ = false;
  double factored_regularization_ = 0;

  Eigen::MatrixXd j_;        // J = L⁻ᵀ Q (n×n)
  Eigen::MatrixXd r_;        // R, upper triangular in its leading q×q block (n×n)
  Eigen::VectorXd x_;        // current primal iterate (n)
  Eigen::VectorXd x_free_;   // unconstrained minimum −H⁻¹g (n)
  Eigen::VectorXd d_;        // Jᵀ n_p (n)
  Eigen::VectorXd z_;        // primal step direction (n)
  Eigen::VectorXd r_step_;   // dual step direction R⁻¹ d₁ (n)
  Eigen::VectorXd u_;        // multipliers of the active set, ≥ 0 for inequalities (n)
  Eigen::VectorXd work_;     // scratch (n)
  Eigen::VectorXd rotation_scratch_;  // scratch of rotate() (n)
  Eigen::VectorXd ineq_value_;  // A x (mi)
  Eigen::VectorXd ineq_norm_;   // ‖A row‖ (mi)
  std::vector<int> active_;       // constraint id per active position (capacity n)
  std::vector<int8_t> active_side_;
  std::vector<int8_t> state_;     // per constraint id: 0 inactive, ±1 active side, 2 dependent equality
  std::vector<int> top_;          // per column of J: first row that may be non-zero
  std::vector<int> last_nonzero_; // per general row (equalities, then inequalities): last non-zero column
  std::vector<int> eq_order_;     // equalities, sparsest (smallest last non-zero) first
  int q_ = 0;

  std::vector<int> previous_active_;  // hot start: active inequalities of the last optimum
  std::vector<int8_t> previous_side_;
  int previous_count_ = 0;
};

}  // namespace robodyn::qp
