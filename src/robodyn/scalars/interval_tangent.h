// robodyn::IntervalTangent: forward-mode differentiation over intervals (value and one
// directional derivative, both Interval), for enclosures of derivatives over a box. The
// centered (mean-value) form of interval_dynamics uses it:
//   f([q]) ⊆ f(q_c) + Σ_k ∂f/∂q_k([q]) · ([q_k] − q_c,k)     (q_c: the box's midpoint),
// whose over-estimate shrinks quadratically with the box instead of linearly.
// Reference: Moore, Kearfott & Cloud, "Introduction to Interval Analysis" (SIAM 2009), §6.4.
#pragma once

#include "robodyn/scalars/interval.h"

namespace robodyn {

struct IntervalTangent {
  Interval v;      ///< value
  Interval d = 0;  ///< derivative along the seeded direction

  IntervalTangent() : v(0.0) {}
  IntervalTangent(double x) : v(x) {}  // NOLINT: constants
  IntervalTangent(int x) : v(x) {}     // NOLINT
  IntervalTangent(const Interval& value, const Interval& derivative) : v(value), d(derivative) {}
  explicit IntervalTangent(const Interval& value) : v(value) {}

  IntervalTangent& operator+=(const IntervalTangent& o) { v += o.v; d += o.d; return *this; }
  IntervalTangent& operator-=(const IntervalTangent& o) { v -= o.v; d -= o.d; return *this; }
  IntervalTangent& operator*=(const IntervalTangent& o) {
    d = Interval(d * o.v) + Interval(v * o.d);
    v *= o.v;
    return *this;
  }
  IntervalTangent& operator/=(const IntervalTangent& o) {
    const Interval q = v / o.v;
    d = Interval(d - Interval(q * o.d)) / o.v;
    v = q;
    return *this;
  }
};

inline IntervalTangent operator-(const IntervalTangent& a) { return {Interval(-a.v), Interval(-a.d)}; }
inline IntervalTangent operator+(const IntervalTangent& a) { return a; }
inline IntervalTangent operator+(IntervalTangent a, const IntervalTangent& b) { return a += b; }
inline IntervalTangent operator-(IntervalTangent a, const IntervalTangent& b) { return a -= b; }
inline IntervalTangent operator*(IntervalTangent a, const IntervalTangent& b) { return a *= b; }
inline IntervalTangent operator/(IntervalTangent a, const IntervalTangent& b) { return a /= b; }

// Comparisons on the value intervals: decided or throwing, as for Interval.
inline bool operator<(const IntervalTangent& a, const IntervalTangent& b) { return a.v < b.v; }
inline bool operator>(const IntervalTangent& a, const IntervalTangent& b) { return a.v > b.v; }
inline bool operator<=(const IntervalTangent& a, const IntervalTangent& b) { return a.v <= b.v; }
inline bool operator>=(const IntervalTangent& a, const IntervalTangent& b) { return a.v >= b.v; }

inline IntervalTangent sin(const IntervalTangent& a) { return {Interval(sin(a.v)), Interval(cos(a.v) * a.d)}; }
inline IntervalTangent cos(const IntervalTangent& a) { return {Interval(cos(a.v)), Interval(-sin(a.v) * a.d)}; }
inline IntervalTangent sqrt(const IntervalTangent& a) {
  const Interval s = sqrt(a.v);
  return {s, Interval(a.d / Interval(s * 2.0))};
}

}  // namespace robodyn

namespace Eigen {
template <>
struct NumTraits<robodyn::IntervalTangent> : GenericNumTraits<robodyn::IntervalTangent> {
  using Real = robodyn::IntervalTangent;
  using NonInteger = robodyn::IntervalTangent;
  using Nested = robodyn::IntervalTangent;
  using Literal = robodyn::IntervalTangent;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1,
         ReadCost = 4, AddCost = 20, MulCost = 60 };
  static inline Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
  static inline Real dummy_precision() { return Real(1e-12); }
  static inline Real highest() { return Real(std::numeric_limits<double>::max()); }
  static inline Real lowest() { return Real(std::numeric_limits<double>::lowest()); }
  static inline int digits10() { return std::numeric_limits<double>::digits10; }
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<robodyn::IntervalTangent, double, BinaryOp> { using ReturnType = robodyn::IntervalTangent; };
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, robodyn::IntervalTangent, BinaryOp> { using ReturnType = robodyn::IntervalTangent; };
}  // namespace Eigen
