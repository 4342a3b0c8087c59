// robodyn::Symbolic: a GiNaC expression as a scalar, so the generic dynamics code prints
// closed forms. GiNaC::ex cannot go through Eigen unchanged: its comparisons build
// relationals that convert to `false` when undecidable (a branch would silently pick a
// side), and its double constructor makes floating-point numbers (so 0.5 x − x/2 would not
// cancel exactly). This thin adapter fixes both:
//   - a double constant becomes the exact rational with the smallest denominator ≤ 10⁶ that
//     rounds to it (0.1 → 1/10, 0.08333… → 1/12), else its exact binary value;
//   - comparisons decide only between numbers and throw robodyn::Error otherwise.
// Available only when GiNaC was found (ROBODYN_HAVE_GINAC).
#pragma once

#include <Eigen/Core>
#include <ginac/ginac.h>
#include <ostream>
#include <string>

namespace robodyn {

class Symbolic {
 public:
  Symbolic() : e_(0) {}
  Symbolic(int i) : e_(i) {}                   // NOLINT: constants
  Symbolic(double d) : e_(exact_number(d)) {}  // NOLINT: constants
  Symbolic(GiNaC::ex e) : e_(std::move(e)) {}  // NOLINT: expressions
  /// A new symbol named `name` (GiNaC matches symbols by identity, not by name: keep it).
  static Symbolic symbol(const std::string& name) { return Symbolic(GiNaC::ex(GiNaC::symbol(name))); }
  /// The exact GiNaC number of a double (see the header comment).
  static GiNaC::ex exact_number(double d);

  const GiNaC::ex& ex() const { return e_; }

  Symbolic& operator+=(const Symbolic& o) { e_ += o.e_; return *this; }
  Symbolic& operator-=(const Symbolic& o) { e_ -= o.e_; return *this; }
  Symbolic& operator*=(const Symbolic& o) { e_ *= o.e_; return *this; }
  Symbolic& operator/=(const Symbolic& o) { e_ /= o.e_; return *this; }

 private:
  GiNaC::ex e_;
};

inline Symbolic operator-(const Symbolic& a) { return Symbolic(-a.ex()); }
inline Symbolic operator+(const Symbolic& a) { return a; }
inline Symbolic operator+(const Symbolic& a, const Symbolic& b) { return Symbolic(a.ex() + b.ex()); }
inline Symbolic operator-(const Symbolic& a, const Symbolic& b) { return Symbolic(a.ex() - b.ex()); }
inline Symbolic operator*(const Symbolic& a, const Symbolic& b) { return Symbolic(a.ex() * b.ex()); }
inline Symbolic operator/(const Symbolic& a, const Symbolic& b) { return Symbolic(a.ex() / b.ex()); }

/// −1, 0 or 1 when a − b is a number; robodyn::Error naming the comparison otherwise.
int symbolic_compare(const Symbolic& a, const Symbolic& b, const char* op);
inline bool operator<(const Symbolic& a, const Symbolic& b) { return symbolic_compare(a, b, "<") < 0; }
inline bool operator>(const Symbolic& a, const Symbolic& b) { return symbolic_compare(a, b, ">") > 0; }
inline bool operator<=(const Symbolic& a, const Symbolic& b) { return symbolic_compare(a, b, "<=") <= 0; }
inline bool operator>=(const Symbolic& a, const Symbolic& b) { return symbolic_compare(a, b, ">=") >= 0; }
inline bool operator==(const Symbolic& a, const Symbolic& b) { return symbolic_compare(a, b, "==") == 0; }
inline bool operator!=(const Symbolic& a, const Symbolic& b) { return symbolic_compare(a, b, "!=") != 0; }

inline Symbolic sin(const Symbolic& a) { return Symbolic(GiNaC::sin(a.ex())); }
inline Symbolic cos(const Symbolic& a) { return Symbolic(GiNaC::cos(a.ex())); }
inline Symbolic tan(const Symbolic& a) { return Symbolic(GiNaC::tan(a.ex())); }
inline Symbolic sqrt(const Symbolic& a) { return Symbolic(GiNaC::sqrt(a.ex())); }
inline Symbolic exp(const Symbolic& a) { return Symbolic(GiNaC::exp(a.ex())); }
inline Symbolic log(const Symbolic& a) { return Symbolic(GiNaC::log(a.ex())); }
inline Symbolic abs(const Symbolic& a) { return Symbolic(GiNaC::abs(a.ex())); }
inline Symbolic fabs(const Symbolic& a) { return abs(a); }
inline Symbolic atan2(const Symbolic& y, const Symbolic& x) { return Symbolic(GiNaC::atan2(y.ex(), x.ex())); }
inline Symbolic acos(const Symbolic& a) { return Symbolic(GiNaC::acos(a.ex())); }
inline Symbolic asin(const Symbolic& a) { return Symbolic(GiNaC::asin(a.ex())); }
inline Symbolic pow(const Symbolic& a, const Symbolic& p) { return Symbolic(GiNaC::pow(a.ex(), p.ex())); }

/// Expanded, with sin(x)² → 1 − cos(x)² so that trigonometric identities cancel, and
/// rational functions brought to a normal form: zero expressions become exactly 0.
GiNaC::ex simplify_trig(const GiNaC::ex& e);

inline std::ostream& operator<<(std::ostream& os, const Symbolic& a) { return os << a.ex(); }

}  // namespace robodyn

namespace Eigen {
template <>
struct NumTraits<robodyn::Symbolic> : GenericNumTraits<robodyn::Symbolic> {
  using Real = robodyn::Symbolic;
  using NonInteger = robodyn::Symbolic;
  using Nested = robodyn::Symbolic;
  using Literal = robodyn::Symbolic;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1,
         ReadCost = 1, AddCost = 10, MulCost = 10 };
  static inline Real epsilon() { return Real(0); }
  static inline Real dummy_precision() { return Real(0); }
  static inline Real highest() { return Real(1e300); }
  static inline Real lowest() { return Real(-1e300); }
  static inline int digits10() { return 0; }
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<robodyn::Symbolic, double, BinaryOp> { using ReturnType = robodyn::Symbolic; };
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, robodyn::Symbolic, BinaryOp> { using ReturnType = robodyn::Symbolic; };
}  // namespace Eigen
