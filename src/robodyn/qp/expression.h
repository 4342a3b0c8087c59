// The modelling vocabulary of parameterized QPs (after Parametron.jl): decision variables,
// parameters whose values come from user functions, and affine and quadratic expressions
// built from them with ordinary operators.
//
//   ProblemBuilder b;
//   Variable x = b.add_variables(3, "x");
//   Parameter<Eigen::MatrixXd> A = b.add_matrix_parameter(2, 3, [&](auto out) { out = A_now; });
//   Parameter<double> w = b.add_scalar_parameter([&] { return weight; });
//   b.minimize(w * squared_norm(A * x - b_const) + 0.05 * squared_norm(x));
//   b.add_constraint(x >= 0.0);
//
// Everything here is built once, when the problem is set up (it allocates); a Problem then
// re-evaluates the coefficients into preallocated storage at every solve without
// allocating. A Coefficient is any matrix known before the solve — a constant, a parameter,
// or sums, products and transposes of those — and is evaluated at most once per solve.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace robodyn::qp {

class ProblemBuilder;

/// A contiguous block of decision variables: a vector of `size()` scalars (size 1 for a
/// scalar variable), numbered from `start()` in the problem's variable vector.
class Variable {
 public:
  int start() const { return start_; }
  int size() const { return size_; }
  /// Element i (a scalar variable). Throws robodyn::Error when out of range.
  Variable operator()(int i) const;
  /// Elements [first, first + count). Throws robodyn::Error when out of range.
  Variable segment(int first, int count) const;

 private:
  friend class ProblemBuilder;
  Variable(int start, int size) : start_(start), size_(size) {}
  int start_ = 0;
  int size_ = 0;
};

namespace detail {

/// Evaluation clock shared by every node of a problem: a solve advances `epoch`, which
/// makes every cached parameter value stale (Parametron's dirty flags).
struct Clock {
  std::uint64_t epoch = 1;
};

/// A matrix-valued quantity known before the solve, cached per epoch.
class Node {
 public:
  Node(int rows, int cols, bool constant) : value_(Eigen::MatrixXd::Zero(rows, cols)), constant_(constant) {}
  virtual ~Node() = default;
  /// The value at `epoch`, computing it at most once per epoch.
  const Eigen::MatrixXd& value(std::uint64_t epoch) {
    if (epoch_ != epoch && !(constant_ && epoch_ != 0)) {
      compute(epoch);
      epoch_ = epoch;
    }
    return value_;
  }
  int rows() const { return static_cast<int>(value_.rows()); }
  int cols() const { return static_cast<int>(value_.cols()); }
  /// True when no parameter is involved (the value never changes).
  bool is_constant() const { return constant_; }
  /// For s·I (square, s a 1×1 node): s. Otherwise null.
  virtual const std::shared_ptr<Node>* identity_scale() const { return nullptr; }

 protected:
  virtual void compute(std::uint64_t epoch) = 0;
  Eigen::MatrixXd value_;

 private:
  std::uint64_t epoch_ = 0;
  bool constant_;
};

std::shared_ptr<Node> make_constant_node(const Eigen::MatrixXd& value);
std::shared_ptr<Node> make_parameter_node(int rows, int cols,
                                          std::function<void(Eigen::Ref<Eigen::MatrixXd>)> f);

}  // namespace detail

/// A value supplied by a user function, evaluated lazily at most once per solve.
/// T is double, Eigen::VectorXd or Eigen::MatrixXd.
template <typename T>
class Parameter {
 public:
  /// The current value (evaluates the function if this solve has not needed it yet).
  decltype(auto) value() const {
    const Eigen::MatrixXd& v = node_->value(clock_->epoch);
    if constexpr (std::is_same_v<T, double>) {
      return v(0, 0);
    } else if constexpr (std::is_same_v<T, Eigen::VectorXd>) {
      return v.col(0);
    } else {
      return (v);
    }
  }
  int rows() const { return node_->rows(); }
  int cols() const { return node_->cols(); }
  const std::shared_ptr<detail::Node>& node() const { return node_; }

 private:
  friend class ProblemBuilder;
  Parameter(std::shared_ptr<detail::Node> node, std::shared_ptr<detail::Clock> clock)
      : node_(std::move(node)), clock_(std::move(clock)) {}
  std::shared_ptr<detail::Node> node_;
  std::shared_ptr<detail::Clock> clock_;
};

/// A matrix known before the solve: a constant, a parameter, or an expression of them.
/// Scalars are 1×1 and multiply anything; vectors are one column.
class Coefficient {
 public:
  Coefficient(double constant);                    // NOLINT: implicit on purpose
  template <typename Derived>                      // any Eigen matrix or vector expression
  Coefficient(const Eigen::MatrixBase<Derived>& constant)  // NOLINT
      : node_(detail::make_constant_node(Eigen::MatrixXd(constant))) {}
  template <typename T>
  Coefficient(const Parameter<T>& p) : node_(p.node()) {}  // NOLINT
  explicit Coefficient(std::shared_ptr<detail::Node> node) : node_(std::move(node)) {}

  /// s·I of size n (kept structurally as a scaled identity: cheap, and presolve-friendly).
  static Coefficient identity(int n, Coefficient scale = 1.0);

  int rows() const { return node_->rows(); }
  int cols() const { return node_->cols(); }
  bool is_constant() const { return node_->is_constant(); }
  bool is_scalar() const { return rows() == 1 && cols() == 1; }
  const std::shared_ptr<detail::Node>& node() const { return node_; }

 private:
  std::shared_ptr<detail::Node> node_;
};

Coefficient operator+(const Coefficient& a, const Coefficient& b);
Coefficient operator-(const Coefficient& a, const Coefficient& b);
Coefficient operator-(const Coefficient& a);
/// Matrix product; a 1×1 factor scales the other.
Coefficient operator*(const Coefficient& a, const Coefficient& b);
Coefficient transpose(const Coefficient& a);

/// Σ_k C_k x_k + c: a vector of `rows()` affine functions of the variables.
class AffineExpr {
 public:
  struct Term {
    Variable variable;
    Coefficient coefficient;  // rows × variable.size()
  };

  AffineExpr(const Variable& x);  // NOLINT: a variable is the affine expression I·x
  /// The constant expression c (no variable).
  static AffineExpr constant(const Coefficient& c);

  int rows() const { return rows_; }
  const std::vector<Term>& terms() const { return terms_; }
  /// The constant part (rows × 1), or null when there is none.
  const std::shared_ptr<detail::Node>& constant_part() const { return constant_; }
  bool is_constant() const;  // no parameter anywhere

  AffineExpr& operator+=(const AffineExpr& other);
  AffineExpr& operator-=(const AffineExpr& other);

 private:
  AffineExpr() = default;
  friend AffineExpr operator*(const Coefficient&, const AffineExpr&);
  friend AffineExpr operator+(const AffineExpr&, const Coefficient&);
  int rows_ = 0;
  std::vector<Term> terms_;
  std::shared_ptr<detail::Node> constant_;
};

AffineExpr operator*(const Coefficient& c, const AffineExpr& e);
AffineExpr operator*(const Coefficient& c, const Variable& x);
AffineExpr operator+(AffineExpr a, const AffineExpr& b);
AffineExpr operator-(AffineExpr a, const AffineExpr& b);
AffineExpr operator-(const AffineExpr& a);
AffineExpr operator+(const AffineExpr& a, const Coefficient& c);
AffineExpr operator-(const AffineExpr& a, const Coefficient& c);
AffineExpr operator+(const Coefficient& c, const AffineExpr& a);
AffineExpr operator-(const Coefficient& c, const AffineExpr& a);

/// A scalar quadratic function: Σ weight_k · q_k(x) + constant, each q_k one of
/// ‖e‖², eᵀQe (Q symmetric) or a one-row affine e.
class QuadraticExpr {
 public:
  enum class Kind { kSquaredNorm, kQuadraticForm, kLinear };
  struct Term {
    Kind kind;
    Coefficient weight;       // 1×1
    AffineExpr expr;
    Coefficient form{0.0};    // Q (rows × rows) for kQuadraticForm
  };

  QuadraticExpr() = default;
  QuadraticExpr(const AffineExpr& one_row);  // NOLINT: a scalar affine function
  const std::vector<Term>& terms() const { return terms_; }
  double constant() const { return constant_; }

  QuadraticExpr& operator+=(const QuadraticExpr& other);
  QuadraticExpr& operator+=(double c);

 private:
  friend QuadraticExpr squared_norm(const AffineExpr& e);
  friend QuadraticExpr quadratic_form(const AffineExpr& e, const Coefficient& q);
  friend QuadraticExpr operator*(const Coefficient& w, QuadraticExpr q);
  std::vector<Term> terms_;
  double constant_ = 0.0;
};

/// ‖e‖² = eᵀe.
QuadraticExpr squared_norm(const AffineExpr& e);
/// eᵀ Q e with Q symmetric (only its symmetric part counts).
QuadraticExpr quadratic_form(const AffineExpr& e, const Coefficient& q);
/// cᵀ e for a column c.
QuadraticExpr dot(const Coefficient& c, const AffineExpr& e);
/// Scales by a 1×1 coefficient (constant or parameter weight).
QuadraticExpr operator*(const Coefficient& w, QuadraticExpr q);
QuadraticExpr operator*(QuadraticExpr q, const Coefficient& w);
QuadraticExpr operator+(QuadraticExpr a, const QuadraticExpr& b);
QuadraticExpr operator-(QuadraticExpr a, const QuadraticExpr& b);

/// lower ≤ expr ≤ upper (one side may be absent; both equal for an equality). A 1×1
/// bound applies to every row.
struct ConstraintSpec {
  enum class Kind { kEqual, kLower, kUpper, kRange };
  Kind kind;
  AffineExpr expr;
  Coefficient lower{0.0};
  Coefficient upper{0.0};
};

ConstraintSpec operator==(const AffineExpr& e, const Coefficient& rhs);
ConstraintSpec operator==(const AffineExpr& a, const AffineExpr& b);
ConstraintSpec operator<=(const AffineExpr& e, const Coefficient& upper);
ConstraintSpec operator<=(const AffineExpr& a, const AffineExpr& b);
ConstraintSpec operator<=(const Coefficient& lower, const AffineExpr& e);
ConstraintSpec operator>=(const AffineExpr& e, const Coefficient& lower);
ConstraintSpec operator>=(const AffineExpr& a, const AffineExpr& b);
ConstraintSpec operator>=(const Coefficient& upper, const AffineExpr& e);
/// lower ≤ e ≤ upper.
ConstraintSpec range(const Coefficient& lower, const AffineExpr& e, const Coefficient& upper);

}  // namespace robodyn::qp
