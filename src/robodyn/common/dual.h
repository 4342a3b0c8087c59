// Forward-mode automatic differentiation: a dual number value + ε·derivative with one
// tangent direction. Full Jacobians are assembled column by column (one sweep per input
// direction), which keeps the type small (two doubles), allocation-free and cheap to compile.
// Reference: Griewank & Walther, "Evaluating Derivatives", 2nd ed., ch. 3 (tangent mode).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <ostream>

namespace robodyn {

struct Dual {
  double v = 0.0;  ///< value
  double d = 0.0;  ///< derivative along the seeded direction

  constexpr Dual() = default;
  constexpr Dual(double value) : v(value), d(0.0) {}  // NOLINT: implicit from constants
  constexpr Dual(double value, double derivative) : v(value), d(derivative) {}

  Dual& operator+=(const Dual& o) { v += o.v; d += o.d; return *this; }
  Dual& operator-=(const Dual& o) { v -= o.v; d -= o.d; return *this; }
  Dual& operator*=(const Dual& o) { d = d * o.v + v * o.d; v *= o.v; return *this; }
  Dual& operator/=(const Dual& o) {
    const double inv = 1.0 / o.v;
    d = (d - v * inv * o.d) * inv;
    v *= inv;
    return *this;
  }
};

inline Dual operator-(const Dual& a) { return {-a.v, -a.d}; }
inline Dual operator+(const Dual& a) { return a; }
inline Dual operator+(Dual a, const Dual& b) { return a += b; }
inline Dual operator-(Dual a, const Dual& b) { return a -= b; }
inline Dual operator*(Dual a, const Dual& b) { return a *= b; }
inline Dual operator/(Dual a, const Dual& b) { return a /= b; }
inline Dual operator+(Dual a, double b) { a.v += b; return a; }
inline Dual operator+(double b, Dual a) { a.v += b; return a; }
inline Dual operator-(Dual a, double b) { a.v -= b; return a; }
inline Dual operator-(double b, const Dual& a) { return {b - a.v, -a.d}; }
inline Dual operator*(const Dual& a, double b) { return {a.v * b, a.d * b}; }
inline Dual operator*(double b, const Dual& a) { return {a.v * b, a.d * b}; }
inline Dual operator/(const Dual& a, double b) { return {a.v / b, a.d / b}; }
inline Dual operator/(double b, const Dual& a) { return Dual(b) / a; }

// Comparisons look at the value only (branches follow the primal computation).
inline bool operator<(const Dual& a, const Dual& b) { return a.v < b.v; }
inline bool operator>(const Dual& a, const Dual& b) { return a.v > b.v; }
inline bool operator<=(const Dual& a, const Dual& b) { return a.v <= b.v; }
inline bool operator>=(const Dual& a, const Dual& b) { return a.v >= b.v; }
inline bool operator==(const Dual& a, const Dual& b) { return a.v == b.v; }
inline bool operator!=(const Dual& a, const Dual& b) { return a.v != b.v; }

inline Dual sin(const Dual& a) { return {std::sin(a.v), std::cos(a.v) * a.d}; }
inline Dual cos(const Dual& a) { return {std::cos(a.v), -std::sin(a.v) * a.d}; }
inline Dual tan(const Dual& a) {
  const double t = std::tan(a.v);
  return {t, (1.0 + t * t) * a.d};
}
inline Dual sqrt(const Dual& a) {
  const double s = std::sqrt(a.v);
  return {s, s > 0.0 ? a.d / (2.0 * s) : 0.0};
}
inline Dual exp(const Dual& a) {
  const double e = std::exp(a.v);
  return {e, e * a.d};
}
inline Dual log(const Dual& a) { return {std::log(a.v), a.d / a.v}; }
inline Dual abs(const Dual& a) { return a.v < 0.0 ? -a : a; }
inline Dual fabs(const Dual& a) { return abs(a); }
inline Dual atan2(const Dual& y, const Dual& x) {
  const double r2 = x.v * x.v + y.v * y.v;
  return {std::atan2(y.v, x.v), r2 > 0.0 ? (x.v * y.d - y.v * x.d) / r2 : 0.0};
}
inline Dual acos(const Dual& a) {
  const double s = std::sqrt(std::max(0.0, 1.0 - a.v * a.v));
  return {std::acos(a.v), s > 0.0 ? -a.d / s : 0.0};
}
inline Dual asin(const Dual& a) {
  const double s = std::sqrt(std::max(0.0, 1.0 - a.v * a.v));
  return {std::asin(a.v), s > 0.0 ? a.d / s : 0.0};
}
inline Dual pow(const Dual& a, double p) {
  const double f = std::pow(a.v, p);
  return {f, a.v != 0.0 ? p * f / a.v * a.d : (p == 1.0 ? a.d : 0.0)};
}
inline Dual max(const Dual& a, const Dual& b) { return a.v >= b.v ? a : b; }
inline Dual min(const Dual& a, const Dual& b) { return a.v <= b.v ? a : b; }
inline bool isfinite(const Dual& a) { return std::isfinite(a.v) && std::isfinite(a.d); }
inline bool isnan(const Dual& a) { return std::isnan(a.v) || std::isnan(a.d); }

inline std::ostream& operator<<(std::ostream& os, const Dual& a) {
  return os << a.v << "+" << a.d << "ε";
}

/// The value of a scalar, for double and Dual alike.
inline double value_of(double x) { return x; }
inline double value_of(const Dual& x) { return x.v; }

}  // namespace robodyn

namespace Eigen {
template <>
struct NumTraits<robodyn::Dual> : NumTraits<double> {
  using Real = robodyn::Dual;
  using NonInteger = robodyn::Dual;
  using Nested = robodyn::Dual;
  using Literal = robodyn::Dual;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 0,
         ReadCost = 2, AddCost = 2, MulCost = 3 };
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<robodyn::Dual, double, BinaryOp> { using ReturnType = robodyn::Dual; };
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, robodyn::Dual, BinaryOp> { using ReturnType = robodyn::Dual; };
}  // namespace Eigen
