#include "robodyn/qp/expression.h"

#include <string>

#include "robodyn/common/error.h"

namespace robodyn::qp {
namespace detail {
namespace {

class ConstantNode final : public Node {
 public:
  explicit ConstantNode(const Eigen::MatrixXd& v) : Node(int(v.rows()), int(v.cols()), true) {
    value_ = v;
  }

 private:
  void compute(std::uint64_t) override {}
};

class ParameterNode final : public Node {
 public:
  ParameterNode(int rows, int cols, std::function<void(Eigen::Ref<Eigen::MatrixXd>)> f)
      : Node(rows, cols, false), f_(std::move(f)) {}

 private:
  void compute(std::uint64_t) override { f_(value_); }
  std::function<void(Eigen::Ref<Eigen::MatrixXd>)> f_;
};

class IdentityNode final : public Node {
 public:
  IdentityNode(int n, std::shared_ptr<Node> scale)
      : Node(n, n, scale->is_constant()), scale_(std::move(scale)) {}
  const std::shared_ptr<Node>* identity_scale() const override { return &scale_; }

 private:
  void compute(std::uint64_t epoch) override {
    value_.setZero();
    value_.diagonal().setConstant(scale_->value(epoch)(0, 0));
  }
  std::shared_ptr<Node> scale_;
};

class ProductNode final : public Node {
 public:
  ProductNode(int rows, int cols, std::shared_ptr<Node> a, std::shared_ptr<Node> b)
      : Node(rows, cols, a->is_constant() && b->is_constant()), a_(std::move(a)), b_(std::move(b)) {}

 private:
  void compute(std::uint64_t epoch) override {
    const Eigen::MatrixXd& a = a_->value(epoch);
    const Eigen::MatrixXd& b = b_->value(epoch);
    if (a.size() == 1) {
      value_ = a(0, 0) * b;
    } else if (b.size() == 1) {
      value_ = b(0, 0) * a;
    } else {
      value_.noalias() = a * b;
    }
  }
  std::shared_ptr<Node> a_, b_;
};

class SumNode final : public Node {
 public:
  SumNode(std::shared_ptr<Node> a, std::shared_ptr<Node> b, double sign_b)
      : Node(a->rows(), a->cols(), a->is_constant() && b->is_constant()),
        a_(std::move(a)), b_(std::move(b)), sign_b_(sign_b) {}

 private:
  void compute(std::uint64_t epoch) override {
    value_ = a_->value(epoch);
    value_ += sign_b_ * b_->value(epoch);
  }
  std::shared_ptr<Node> a_, b_;
  double sign_b_;
};

class TransposeNode final : public Node {
 public:
  explicit TransposeNode(std::shared_ptr<Node> a)
      : Node(a->cols(), a->rows(), a->is_constant()), a_(std::move(a)) {}

 private:
  void compute(std::uint64_t epoch) override { value_ = a_->value(epoch).transpose(); }
  std::shared_ptr<Node> a_;
};

std::string shape(const Coefficient& c) {
  return std::to_string(c.rows()) + "x" + std::to_string(c.cols());
}

}  // namespace

std::shared_ptr<Node> make_constant_node(const Eigen::MatrixXd& value) {
  return std::make_shared<ConstantNode>(value);
}

std::shared_ptr<Node> make_parameter_node(int rows, int cols,
                                          std::function<void(Eigen::Ref<Eigen::MatrixXd>)> f) {
  return std::make_shared<ParameterNode>(rows, cols, std::move(f));
}

}  // namespace detail

using detail::Node;

Variable Variable::operator()(int i) const {
  if (i < 0 || i >= size_) {
    throw Error("qp: variable element " + std::to_string(i) + " out of range; the variable has " +
                std::to_string(size_) + " elements");
  }
  return Variable(start_ + i, 1);
}

Variable Variable::segment(int first, int count) const {
  if (first < 0 || count < 0 || first + count > size_) {
    throw Error("qp: variable segment [" + std::to_string(first) + ", " +
                std::to_string(first + count) + ") out of range; the variable has " +
                std::to_string(size_) + " elements");
  }
  return Variable(start_ + first, count);
}

Coefficient::Coefficient(double constant)
    : node_(std::make_shared<detail::ConstantNode>(Eigen::MatrixXd::Constant(1, 1, constant))) {}

Coefficient Coefficient::identity(int n, Coefficient scale) {
  if (!scale.is_scalar()) throw Error("qp: the scale of an identity must be 1x1, got " + detail::shape(scale));
  return Coefficient(std::make_shared<detail::IdentityNode>(n, scale.node()));
}

Coefficient operator+(const Coefficient& a, const Coefficient& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    throw Error("qp: cannot add coefficients of sizes " + detail::shape(a) + " and " + detail::shape(b));
  }
  return Coefficient(std::make_shared<detail::SumNode>(a.node(), b.node(), 1.0));
}

Coefficient operator-(const Coefficient& a, const Coefficient& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    throw Error("qp: cannot subtract coefficients of sizes " + detail::shape(a) + " and " +
                detail::shape(b));
  }
  return Coefficient(std::make_shared<detail::SumNode>(a.node(), b.node(), -1.0));
}

Coefficient operator-(const Coefficient& a) { return Coefficient(-1.0) * a; }

Coefficient operator*(const Coefficient& a, const Coefficient& b) {
  if (a.is_scalar() && b.node()->identity_scale()) {  // s·(t·I) stays a scaled identity
    return Coefficient::identity(b.rows(), a * Coefficient(*b.node()->identity_scale()));
  }
  if (b.is_scalar() && a.node()->identity_scale()) {
    return Coefficient::identity(a.rows(), Coefficient(*a.node()->identity_scale()) * b);
  }
  // M·(s·I) = s·M and (s·I)·M = s·M: never form a product with an identity (a variable's
  // coefficient is I, so A * x would otherwise cost a matrix product at every solve).
  for (const auto& [matrix, identity] : {std::pair{&a, &b}, std::pair{&b, &a}}) {
    const auto* scale = identity->node()->identity_scale();
    if (!scale || matrix->is_scalar()) continue;
    if (a.cols() != b.rows()) break;  // reported below
    if ((*scale)->is_constant() && (*scale)->value(1)(0, 0) == 1.0) return *matrix;
    return *matrix * Coefficient(*scale);
  }
  int rows, cols;
  if (a.is_scalar()) {
    rows = b.rows(), cols = b.cols();
  } else if (b.is_scalar()) {
    rows = a.rows(), cols = a.cols();
  } else if (a.cols() == b.rows()) {
    rows = a.rows(), cols = b.cols();
  } else {
    throw Error("qp: cannot multiply coefficients of sizes " + detail::shape(a) + " and " +
                detail::shape(b));
  }
  return Coefficient(std::make_shared<detail::ProductNode>(rows, cols, a.node(), b.node()));
}

Coefficient transpose(const Coefficient& a) {
  if (a.node()->identity_scale()) return a;
  return Coefficient(std::make_shared<detail::TransposeNode>(a.node()));
}

AffineExpr::AffineExpr(const Variable& x)
    : rows_(x.size()), terms_{Term{x, Coefficient::identity(x.size())}} {}

AffineExpr AffineExpr::constant(const Coefficient& c) {
  if (c.cols() != 1) throw Error("qp: a constant affine expression must be a column, got " + detail::shape(c));
  AffineExpr e;
  e.rows_ = c.rows();
  e.constant_ = c.node();
  return e;
}

bool AffineExpr::is_constant() const {
  for (const Term& t : terms_) {
    if (!t.coefficient.is_constant()) return false;
  }
  return !constant_ || constant_->is_constant();
}

AffineExpr& AffineExpr::operator+=(const AffineExpr& other) {
  if (other.rows_ != rows_) {
    throw Error("qp: cannot add affine expressions of " + std::to_string(rows_) + " and " +
                std::to_string(other.rows_) + " rows");
  }
  terms_.insert(terms_.end(), other.terms_.begin(), other.terms_.end());
  if (other.constant_) {
    constant_ = constant_ ? std::make_shared<detail::SumNode>(constant_, other.constant_, 1.0)
                          : other.constant_;
  }
  return *this;
}

AffineExpr& AffineExpr::operator-=(const AffineExpr& other) { return *this += -other; }

AffineExpr operator*(const Coefficient& c, const AffineExpr& e) {
  const bool scalar = c.is_scalar();
  if (!scalar && c.cols() != e.rows()) {
    throw Error("qp: cannot multiply a " + detail::shape(c) + " coefficient by an affine expression of " +
                std::to_string(e.rows()) + " rows");
  }
  AffineExpr out;
  out.rows_ = scalar ? e.rows() : c.rows();
  for (const AffineExpr::Term& t : e.terms()) {
    out.terms_.push_back({t.variable, c * t.coefficient});
  }
  if (e.constant_part()) out.constant_ = (c * Coefficient(e.constant_part())).node();
  return out;
}

AffineExpr operator*(const Coefficient& c, const Variable& x) { return c * AffineExpr(x); }
AffineExpr operator+(AffineExpr a, const AffineExpr& b) { return a += b; }
AffineExpr operator-(AffineExpr a, const AffineExpr& b) { return a -= b; }
AffineExpr operator-(const AffineExpr& a) { return Coefficient(-1.0) * a; }

AffineExpr operator+(const AffineExpr& a, const Coefficient& c) {
  Coefficient column = c;
  if (c.is_scalar() && a.rows() != 1) column = Coefficient(Eigen::VectorXd::Ones(a.rows())) * c;
  return a + AffineExpr::constant(column);
}
AffineExpr operator-(const AffineExpr& a, const Coefficient& c) { return a + (-c); }
AffineExpr operator+(const Coefficient& c, const AffineExpr& a) { return a + c; }
AffineExpr operator-(const Coefficient& c, const AffineExpr& a) { return (-a) + c; }

QuadraticExpr::QuadraticExpr(const AffineExpr& one_row) {
  if (one_row.rows() != 1) {
    throw Error("qp: only a one-row affine expression is a scalar objective term; this one has " +
                std::to_string(one_row.rows()) + " rows (use squared_norm or dot)");
  }
  terms_.push_back({Kind::kLinear, Coefficient(1.0), one_row, Coefficient(0.0)});
}

QuadraticExpr& QuadraticExpr::operator+=(const QuadraticExpr& other) {
  terms_.insert(terms_.end(), other.terms_.begin(), other.terms_.end());
  constant_ += other.constant_;
  return *this;
}

QuadraticExpr& QuadraticExpr::operator+=(double c) {
  constant_ += c;
  return *this;
}

QuadraticExpr squared_norm(const AffineExpr& e) {
  QuadraticExpr q;
  q.terms_.push_back({QuadraticExpr::Kind::kSquaredNorm, Coefficient(1.0), e, Coefficient(0.0)});
  return q;
}

QuadraticExpr quadratic_form(const AffineExpr& e, const Coefficient& form) {
  if (form.rows() != e.rows() || form.cols() != e.rows()) {
    throw Error("qp: quadratic_form needs a " + std::to_string(e.rows()) + "x" +
                std::to_string(e.rows()) + " matrix, got " + detail::shape(form));
  }
  QuadraticExpr q;
  q.terms_.push_back({QuadraticExpr::Kind::kQuadraticForm, Coefficient(1.0), e, form});
  return q;
}

QuadraticExpr dot(const Coefficient& c, const AffineExpr& e) {
  if (c.cols() != 1 || c.rows() != e.rows()) {
    throw Error("qp: dot needs a column of " + std::to_string(e.rows()) + " rows, got " +
                detail::shape(c));
  }
  return QuadraticExpr(transpose(c) * e);
}

QuadraticExpr operator*(const Coefficient& w, QuadraticExpr q) {
  if (!w.is_scalar()) throw Error("qp: an objective weight must be 1x1, got " + detail::shape(w));
  for (QuadraticExpr::Term& t : q.terms_) t.weight = w * t.weight;
  if (q.constant_ != 0.0) {
    if (!w.is_constant()) {
      throw Error("qp: a parameter weight cannot scale a constant objective term");
    }
    q.constant_ *= w.node()->value(1)(0, 0);
  }
  return q;
}

QuadraticExpr operator*(QuadraticExpr q, const Coefficient& w) { return w * std::move(q); }
QuadraticExpr operator+(QuadraticExpr a, const QuadraticExpr& b) { return a += b; }
QuadraticExpr operator-(QuadraticExpr a, const QuadraticExpr& b) { return a += Coefficient(-1.0) * b; }

namespace {
void check_bound(const AffineExpr& e, const Coefficient& bound) {
  if (bound.cols() != 1 || (bound.rows() != e.rows() && bound.rows() != 1)) {
    throw Error("qp: a constraint bound must be 1x1 or a column of " + std::to_string(e.rows()) +
                " rows, got " + detail::shape(bound));
  }
}
ConstraintSpec make(ConstraintSpec::Kind kind, const AffineExpr& e, const Coefficient& lower,
                    const Coefficient& upper) {
  check_bound(e, lower);
  check_bound(e, upper);
  return ConstraintSpec{kind, e, lower, upper};
}
}  // namespace

ConstraintSpec operator==(const AffineExpr& e, const Coefficient& rhs) {
  return make(ConstraintSpec::Kind::kEqual, e, rhs, rhs);
}
ConstraintSpec operator==(const AffineExpr& a, const AffineExpr& b) { return (a - b) == 0.0; }
ConstraintSpec operator<=(const AffineExpr& e, const Coefficient& upper) {
  return make(ConstraintSpec::Kind::kUpper, e, 0.0, upper);
}
ConstraintSpec operator<=(const AffineExpr& a, const AffineExpr& b) { return (a - b) <= 0.0; }
ConstraintSpec operator<=(const Coefficient& lower, const AffineExpr& e) { return e >= lower; }
ConstraintSpec operator>=(const AffineExpr& e, const Coefficient& lower) {
  return make(ConstraintSpec::Kind::kLower, e, lower, 0.0);
}
ConstraintSpec operator>=(const AffineExpr& a, const AffineExpr& b) { return (a - b) >= 0.0; }
ConstraintSpec operator>=(const Coefficient& upper, const AffineExpr& e) { return e <= upper; }
ConstraintSpec range(const Coefficient& lower, const AffineExpr& e, const Coefficient& upper) {
  return make(ConstraintSpec::Kind::kRange, e, lower, upper);
}

}  // namespace robodyn::qp
