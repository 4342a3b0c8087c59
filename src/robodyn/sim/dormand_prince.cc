// DormandPrince54Integrator (dormand_prince.h), instantiated for double and Dual.
#include "robodyn/sim/dormand_prince.h"

#include <algorithm>
#include <cmath>

#include "robodyn/common/error.h"

namespace robodyn {

namespace {
// Hairer, Nørsett & Wanner I, Table II.5.2.
constexpr double kC[7] = {0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1, 1};
constexpr double kA[7][6] = {
    {0, 0, 0, 0, 0, 0},
    {1.0 / 5, 0, 0, 0, 0, 0},
    {3.0 / 40, 9.0 / 40, 0, 0, 0, 0},
    {44.0 / 45, -56.0 / 15, 32.0 / 9, 0, 0, 0},
    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729, 0, 0},
    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656, 0},
    {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84}};
// 5th-order weights are the last row of A (FSAL); E = b5 − b4.
constexpr double kE[7] = {71.0 / 57600, 0, -71.0 / 16695, 71.0 / 1920, -17253.0 / 339200, 22.0 / 525, -1.0 / 40};
}  // namespace

template <typename T>
DormandPrince54Integrator<T>::DormandPrince54Integrator(MechanismOde<T>& ode, const IntegratorOptions& options)
    : Integrator<T>(ode), options_(options), h_(options.dt) {
  if (!(options.abs_tol > 0 && options.rel_tol >= 0 && options.dt > 0 && options.min_step > 0 &&
        options.max_step >= options.min_step))
    throw Error("Dormand-Prince: expected abs_tol > 0, rel_tol >= 0, dt > 0, 0 < min_step <= max_step");
  for (VecX<T>& k : k_) k.setZero(ode.nx());
  for (VecX<T>* v : {&y_, &x5_, &x0_, &f0_, &x1_}) v->setZero(ode.nx());
}

template <typename T>
double DormandPrince54Integrator<T>::step(double t, VecX<T>& x, double h_max) {
  MechanismOde<T>& f = *this->ode_;
  if (!have_first_) {
    if (!f.derivatives(t, x, k_[0])) return 0.0;
    have_first_ = true;
  }
  const int n = static_cast<int>(x.size());
  bool limited_by_caller = false;
  for (;;) {
    double h = std::min(h_, options_.max_step);
    if (h >= h_max) {
      h = h_max;
      limited_by_caller = true;
    } else {
      limited_by_caller = false;
    }
    bool ok = true;
    for (int i = 1; i < 7; ++i) {
      y_ = x;
      for (int j = 0; j < i; ++j)
        if (kA[i][j] != 0.0) y_ += (h * kA[i][j]) * k_[j];
      ok &= f.derivatives(t + kC[i] * h, y_, k_[i]);
    }
    if (!ok) return 0.0;
    // y_ holds the 5th-order solution (stage 7 is evaluated there: FSAL).
    double sum = 0.0;
    bool finite = true;
    for (int i = 0; i < n; ++i) {
      double e = 0.0;
      for (int s = 0; s < 7; ++s)
        if (kE[s] != 0.0) e += kE[s] * value_of(k_[s][i]);
      e *= h;
      const double scale = options_.abs_tol + options_.rel_tol * std::max(std::abs(value_of(x[i])), std::abs(value_of(y_[i])));
      const double r = e / scale;
      sum += r * r;
      finite &= std::isfinite(value_of(y_[i]));
    }
    const double err = finite ? std::sqrt(sum / std::max(1, n)) : INFINITY;
    if (err <= 1.0) {
      x0_ = x;
      f0_ = k_[0];
      x = y_;
      x1_ = y_;
      t0_ = t;
      h_last_ = h;
      std::swap(k_[0], k_[6]);  // FSAL: f(t + h, x₁) is the next step's first stage
      const double factor = err > 0 ? std::clamp(0.9 * std::pow(err, -0.2), 0.2, 5.0) : 5.0;
      // A step shortened to land on a tick or sample says nothing about the next one.
      const double proposal = factor * h;
      h_ = limited_by_caller ? std::max(h_, proposal) : proposal;
      return h;
    }
    ++rejected_;
    h_ = h * (std::isfinite(err) ? std::clamp(0.9 * std::pow(err, -0.2), 0.2, 1.0) : 0.2);
    if (h_ < options_.min_step) return 0.0;
  }
}

template <typename T>
void DormandPrince54Integrator<T>::interpolate(double t, VecX<T>& x) const {
  const double th = h_last_ > 0 ? (t - t0_) / h_last_ : 1.0;
  const double th2 = th * th, th3 = th2 * th;
  const double h00 = 2 * th3 - 3 * th2 + 1, h10 = th3 - 2 * th2 + th, h01 = -2 * th3 + 3 * th2, h11 = th3 - th2;
  x = h00 * x0_ + (h10 * h_last_) * f0_ + h01 * x1_ + (h11 * h_last_) * k_[0];
}

template class DormandPrince54Integrator<double>;
template class DormandPrince54Integrator<Dual>;

}  // namespace robodyn
