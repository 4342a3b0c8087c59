// robodyn::Measurement: linear (first-order) error propagation, as Measurements.jl does. A
// value carries its partial derivatives with respect to independent inputs; each input has
// an id and a standard deviation σ_i, and the standard deviation of any result is
//   σ = sqrt(Σ_i (∂x/∂x_i · σ_i)²),
// so correlations are exact through shared ids (x − x is 0 ± 0, not 0 ± √2 σ).
// Reference: JCGM 100:2008 (GUM) §5.1 (law of propagation of uncertainty, uncorrelated
// inputs); Giordano, "Uncertainty propagation with functionally correlated quantities"
// (arXiv:1610.08716), the design of Measurements.jl.
//
// The partials live in a fixed inline array sorted by id (at most kMaxInputs distinct
// inputs per value), so arithmetic never allocates. Comparisons look at the value only
// (branches follow the nominal computation, as for Dual).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <ostream>

namespace robodyn {

class Measurement {
 public:
  static constexpr int kMaxInputs = 8;
  struct Partial {
    std::uint32_t id;   ///< the independent input
    double sigma;       ///< its standard deviation
    double d;           ///< ∂(this)/∂(input)
  };

  constexpr Measurement() = default;
  constexpr Measurement(double value) : v_(value) {}  // NOLINT: constants are exact
  /// A new independent input value ± sigma (a fresh id; thread-safe).
  static Measurement input(double value, double sigma);

  double value() const { return v_; }
  /// The standard deviation σ.
  double uncertainty() const;
  /// ∂(this)/∂(input); `input` must be an independent input (0 if this does not depend on it).
  double derivative(const Measurement& input) const;
  /// Covariance with another result: Σ_i ∂a/∂x_i ∂b/∂x_i σ_i².
  double covariance(const Measurement& other) const;
  int num_partials() const { return n_; }
  const Partial& partial(int k) const { return p_[k]; }

  Measurement& operator+=(const Measurement& o) { return combine(1.0, o, 1.0, v_ + o.v_); }
  Measurement& operator-=(const Measurement& o) { return combine(1.0, o, -1.0, v_ - o.v_); }
  Measurement& operator*=(const Measurement& o) { return combine(o.v_, o, v_, v_ * o.v_); }
  Measurement& operator/=(const Measurement& o) {
    const double inv = 1.0 / o.v_, q = v_ * inv;
    return combine(inv, o, -q * inv, q);
  }
  Measurement& operator*=(double s) { v_ *= s; for (int k = 0; k < n_; ++k) p_[k].d *= s; return *this; }
  Measurement& operator+=(double s) { v_ += s; return *this; }
  /// f(this) with f' = slope: the chain rule on every partial.
  Measurement apply(double value, double slope) const {
    Measurement r = *this;
    r.v_ = value;
    for (int k = 0; k < n_; ++k) r.p_[k].d *= slope;
    return r;
  }

 private:
  // this ← a·this + b·o on the partials (merge by id), value ← value.
  Measurement& combine(double a, const Measurement& o, double b, double value);

  double v_ = 0.0;
  int n_ = 0;
  std::array<Partial, kMaxInputs> p_{};
};

inline Measurement operator-(Measurement a) { a *= -1.0; return a; }
inline Measurement operator+(const Measurement& a) { return a; }
inline Measurement operator+(Measurement a, const Measurement& b) { return a += b; }
inline Measurement operator-(Measurement a, const Measurement& b) { return a -= b; }
inline Measurement operator*(Measurement a, const Measurement& b) { return a *= b; }
inline Measurement operator/(Measurement a, const Measurement& b) { return a /= b; }
inline Measurement operator+(Measurement a, double b) { return a += b; }
inline Measurement operator+(double b, Measurement a) { return a += b; }
inline Measurement operator-(Measurement a, double b) { return a += -b; }
inline Measurement operator-(double b, const Measurement& a) { return -a + b; }
inline Measurement operator*(Measurement a, double b) { return a *= b; }
inline Measurement operator*(double b, Measurement a) { return a *= b; }
inline Measurement operator/(Measurement a, double b) { return a *= 1.0 / b; }
inline Measurement operator/(double b, const Measurement& a) { return Measurement(b) / a; }

inline bool operator<(const Measurement& a, const Measurement& b) { return a.value() < b.value(); }
inline bool operator>(const Measurement& a, const Measurement& b) { return a.value() > b.value(); }
inline bool operator<=(const Measurement& a, const Measurement& b) { return a.value() <= b.value(); }
inline bool operator>=(const Measurement& a, const Measurement& b) { return a.value() >= b.value(); }
inline bool operator==(const Measurement& a, const Measurement& b) { return a.value() == b.value(); }
inline bool operator!=(const Measurement& a, const Measurement& b) { return a.value() != b.value(); }

inline Measurement sin(const Measurement& a) { return a.apply(std::sin(a.value()), std::cos(a.value())); }
inline Measurement cos(const Measurement& a) { return a.apply(std::cos(a.value()), -std::sin(a.value())); }
inline Measurement tan(const Measurement& a) {
  const double t = std::tan(a.value());
  return a.apply(t, 1.0 + t * t);
}
inline Measurement sqrt(const Measurement& a) {
  const double s = std::sqrt(a.value());
  return a.apply(s, s > 0.0 ? 0.5 / s : 0.0);
}
inline Measurement exp(const Measurement& a) {
  const double e = std::exp(a.value());
  return a.apply(e, e);
}
inline Measurement log(const Measurement& a) { return a.apply(std::log(a.value()), 1.0 / a.value()); }
inline Measurement pow(const Measurement& a, double p) {
  const double f = std::pow(a.value(), p);
  return a.apply(f, a.value() != 0.0 ? p * f / a.value() : (p == 1.0 ? 1.0 : 0.0));
}
inline Measurement abs(const Measurement& a) { return a.value() < 0.0 ? -a : a; }
inline Measurement fabs(const Measurement& a) { return abs(a); }
inline Measurement atan2(const Measurement& y, const Measurement& x) {
  const double r2 = x.value() * x.value() + y.value() * y.value();
  const double angle = std::atan2(y.value(), x.value());
  if (!(r2 > 0.0)) return Measurement(angle);
  return (y * (x.value() / r2) - x * (y.value() / r2)).apply(angle, 1.0);  // (x dy − y dx) / r²
}
inline Measurement acos(const Measurement& a) {
  const double s = std::sqrt(std::max(0.0, 1.0 - a.value() * a.value()));
  return a.apply(std::acos(a.value()), s > 0.0 ? -1.0 / s : 0.0);
}
inline Measurement asin(const Measurement& a) {
  const double s = std::sqrt(std::max(0.0, 1.0 - a.value() * a.value()));
  return a.apply(std::asin(a.value()), s > 0.0 ? 1.0 / s : 0.0);
}
inline Measurement max(const Measurement& a, const Measurement& b) { return a.value() >= b.value() ? a : b; }
inline Measurement min(const Measurement& a, const Measurement& b) { return a.value() <= b.value() ? a : b; }
inline bool isfinite(const Measurement& a) { return std::isfinite(a.value()) && std::isfinite(a.uncertainty()); }
inline bool isnan(const Measurement& a) { return std::isnan(a.value()) || std::isnan(a.uncertainty()); }

inline double value_of(const Measurement& x) { return x.value(); }
/// "value ± σ".
std::ostream& operator<<(std::ostream& os, const Measurement& a);

}  // namespace robodyn

namespace Eigen {
template <>
struct NumTraits<robodyn::Measurement> : NumTraits<double> {
  using Real = robodyn::Measurement;
  using NonInteger = robodyn::Measurement;
  using Nested = robodyn::Measurement;
  using Literal = robodyn::Measurement;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1,
         ReadCost = 4, AddCost = 8, MulCost = 12 };
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<robodyn::Measurement, double, BinaryOp> { using ReturnType = robodyn::Measurement; };
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, robodyn::Measurement, BinaryOp> { using ReturnType = robodyn::Measurement; };
}  // namespace Eigen
