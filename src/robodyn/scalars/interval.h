// robodyn::Interval: a Boost.Interval over double whose every operation encloses the exact
// real result, so that a dynamics algorithm run on boxes of inputs returns boxes that contain
// the result at every point of the input box (up to the dependency over-estimate, never under).
//
// Rounding: instead of switching the FPU rounding mode (Boost's rounded_arith_std, which GCC
// may silently defeat without -frounding-math), each operation is computed in
// round-to-nearest and its exact error is recovered with an error-free transformation
// (TwoSum, or an FMA residual for ×, ÷ and √); the bound moves one ulp outward only when the
// result was inexact. cos is widened by two ulps (glibc documents < 1 ulp error).
//
// Comparisons are Boost's defaults: `a < b` is true or false only when it holds for every
// pair of points, and throws boost::numeric::interval_lib::comparison_error when the boxes
// overlap, so a branch in generic code can never silently follow one side for a box that
// straddles it (see is_certainly_* below for explicit tests).
#pragma once

#include <Eigen/Core>
#include <boost/numeric/interval.hpp>
#include <cmath>
#include <limits>
#include <ostream>
#include <type_traits>

namespace robodyn {
namespace interval_detail {

inline double down(double x) { return std::nextafter(x, -std::numeric_limits<double>::infinity()); }
inline double up(double x) { return std::nextafter(x, std::numeric_limits<double>::infinity()); }
// The rounded result r of an operation whose exact value is r + e (e exact or with e's sign).
inline double lower(double r, double e) { return e < 0.0 || std::isnan(e) ? down(r) : r; }
inline double upper(double r, double e) { return e > 0.0 || std::isnan(e) ? up(r) : r; }
inline double two_sum_error(double a, double b, double s) {
  const double bb = s - a;
  return (a - (s - bb)) + (b - bb);
}

// Near the underflow range an FMA residual may itself be rounded (to 0): report "unknown".
inline double residual(double r, double result) {
  return std::abs(result) < 1e-290 ? std::numeric_limits<double>::quiet_NaN() : r;
}
// x / y = q + r / y with r = x − q y exact (FMA): the sign of the error, or NaN if unknown.
inline double div_error_sign(double q, double x, double y) {
  const double r = residual(std::fma(-q, y, x), q);
  if (std::isnan(r) || !std::isfinite(q)) return std::numeric_limits<double>::quiet_NaN();
  return r == 0.0 ? 0.0 : ((r > 0.0) == (y > 0.0) ? 1.0 : -1.0);
}

/// Boost.Interval rounding policy: correct outward rounding from round-to-nearest.
struct OutwardRounding {
  template <class U> double conv_down(const U& v) {
    const double d = static_cast<double>(v);
    if constexpr (std::is_integral_v<U>) return static_cast<U>(d) > v ? down(d) : d;
    return d;
  }
  template <class U> double conv_up(const U& v) {
    const double d = static_cast<double>(v);
    if constexpr (std::is_integral_v<U>) return static_cast<U>(d) < v ? up(d) : d;
    return d;
  }
  double add_down(double x, double y) { const double s = x + y; return lower(s, two_sum_error(x, y, s)); }
  double add_up(double x, double y) { const double s = x + y; return upper(s, two_sum_error(x, y, s)); }
  double sub_down(double x, double y) { return add_down(x, -y); }
  double sub_up(double x, double y) { return add_up(x, -y); }
  // A zero factor, dividend or radicand gives an exact 0 (rotation matrices are full of them).
  double mul_down(double x, double y) {
    const double p = x * y;
    return x == 0.0 || y == 0.0 ? p : lower(p, residual(std::fma(x, y, -p), p));
  }
  double mul_up(double x, double y) {
    const double p = x * y;
    return x == 0.0 || y == 0.0 ? p : upper(p, residual(std::fma(x, y, -p), p));
  }
  double div_down(double x, double y) { const double q = x / y; return x == 0.0 ? q : lower(q, div_error_sign(q, x, y)); }
  double div_up(double x, double y) { const double q = x / y; return x == 0.0 ? q : upper(q, div_error_sign(q, x, y)); }
  double median(double x, double y) { return 0.5 * (x + y); }
  double sqrt_down(double x) { const double s = std::sqrt(x); return x == 0.0 ? s : lower(s, residual(std::fma(-s, s, x), x)); }
  double sqrt_up(double x) { const double s = std::sqrt(x); return x == 0.0 ? s : upper(s, residual(std::fma(-s, s, x), x)); }
  double int_down(double x) { return std::floor(x); }
  double int_up(double x) { return std::ceil(x); }
  // Boost derives sin from cos on monotone pieces; glibc's cos is within one ulp.
  double cos_down(double x) { return std::max(-1.0, down(down(std::cos(x)))); }
  double cos_up(double x) { return std::min(1.0, up(up(std::cos(x)))); }
  double exp_down(double x) { return std::max(0.0, down(down(std::exp(x)))); }
  double exp_up(double x) { return up(up(std::exp(x))); }
  double log_down(double x) { return down(down(std::log(x))); }
  double log_up(double x) { return up(up(std::log(x))); }
};

}  // namespace interval_detail

using BoostInterval = boost::numeric::interval<
    double, boost::numeric::interval_lib::policies<
                boost::numeric::interval_lib::save_state_nothing<interval_detail::OutwardRounding>,
                boost::numeric::interval_lib::checking_strict<double>>>;

/// Boost's interval with only these constructors: its own constructor template accepts any
/// type, which makes every Eigen expression look convertible to a scalar and Eigen's
/// matrix products ambiguous. Boost's operators and functions apply through the base.
class Interval : public BoostInterval {
 public:
  Interval() : BoostInterval(0.0) {}
  Interval(double x) : BoostInterval(x) {}  // NOLINT: constants are exact
  Interval(int x) : BoostInterval(static_cast<double>(x)) {}  // NOLINT
  Interval(double lower, double upper) : BoostInterval(lower, upper) {}
  Interval(const BoostInterval& x) : BoostInterval(x) {}  // NOLINT: results of Boost's operations
};

/// Whether every point of a is below (above) every point of b.
inline bool is_certainly_less(const Interval& a, const Interval& b) { return a.upper() < b.lower(); }
inline bool is_certainly_greater(const Interval& a, const Interval& b) { return a.lower() > b.upper(); }
/// [x − r, x + r] exactly (both bounds rounded outward).
inline Interval interval_around(double x, double r) {
  interval_detail::OutwardRounding rnd;
  return Interval(rnd.sub_down(x, r), rnd.add_up(x, r));
}
/// Whether x lies in a, with a slack of `tol` on both sides.
inline bool interval_contains(const Interval& a, double x, double tol = 0.0) {
  return x >= a.lower() - tol && x <= a.upper() + tol;
}
/// The smallest interval containing a and b.
inline Interval interval_hull(const Interval& a, const Interval& b) {
  return boost::numeric::hull(static_cast<const BoostInterval&>(a), static_cast<const BoostInterval&>(b));
}
/// The midpoint as a double (for printing and value-based logic).
inline double value_of(const Interval& x) { return boost::numeric::median(x); }

}  // namespace robodyn

namespace Eigen {
template <>
struct NumTraits<robodyn::Interval> : GenericNumTraits<robodyn::Interval> {
  using Real = robodyn::Interval;
  using NonInteger = robodyn::Interval;
  using Nested = robodyn::Interval;
  using Literal = robodyn::Interval;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1,
         ReadCost = 2, AddCost = 10, MulCost = 20 };
  static inline Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
  static inline Real dummy_precision() { return Real(1e-12); }
  static inline Real highest() { return Real(std::numeric_limits<double>::max()); }
  static inline Real lowest() { return Real(std::numeric_limits<double>::lowest()); }
  static inline int digits10() { return std::numeric_limits<double>::digits10; }
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<robodyn::Interval, double, BinaryOp> { using ReturnType = robodyn::Interval; };
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, robodyn::Interval, BinaryOp> { using ReturnType = robodyn::Interval; };
}  // namespace Eigen
