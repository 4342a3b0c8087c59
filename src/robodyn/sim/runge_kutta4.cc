// RungeKutta4Integrator (runge_kutta4.h) and the integrator factory; instantiated for double
// and Dual.
#include "robodyn/sim/runge_kutta4.h"

#include <type_traits>

#include "robodyn/common/error.h"
#include "robodyn/sim/dormand_prince.h"
#include "robodyn/sim/munthe_kaas.h"
#include "robodyn/sim/rosenbrock.h"

namespace robodyn {

template <typename T>
RungeKutta4Integrator<T>::RungeKutta4Integrator(MechanismOde<T>& ode, double dt)
    : Integrator<T>(ode), dt_(dt) {
  if (!(dt > 0)) throw Error("RK4: the step must be positive (got " + std::to_string(dt) + " s)");
  for (VecX<T>* k : {&k1_, &k2_, &k3_, &k4_, &y_}) k->setZero(ode.nx());
}

template <typename T>
double RungeKutta4Integrator<T>::step(double t, VecX<T>& x, double h_max) {
  const double h = std::min(dt_, h_max);
  MechanismOde<T>& f = *this->ode_;
  bool ok = f.derivatives(t, x, k1_);
  y_ = x + (0.5 * h) * k1_;
  ok &= f.derivatives(t + 0.5 * h, y_, k2_);
  y_ = x + (0.5 * h) * k2_;
  ok &= f.derivatives(t + 0.5 * h, y_, k3_);
  y_ = x + h * k3_;
  ok &= f.derivatives(t + h, y_, k4_);
  x += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
  return ok ? h : 0.0;
}

IntegratorKind integrator_kind_from_name(const std::string& name) {
  if (name == "rk4") return IntegratorKind::rk4;
  if (name == "mk4" || name == "munthe-kaas" || name == "munthe_kaas4") return IntegratorKind::munthe_kaas4;
  if (name == "dopri5" || name == "dormand-prince" || name == "adaptive") return IntegratorKind::dormand_prince;
  if (name == "ros2" || name == "rosenbrock") return IntegratorKind::rosenbrock2;
  throw Error("unknown integrator '" + name +
              "'; expected rk4, mk4 (Munthe-Kaas RK4), dopri5 (adaptive) or ros2 (stiff Rosenbrock)");
}

const char* integrator_name(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::rk4: return "rk4";
    case IntegratorKind::munthe_kaas4: return "mk4";
    case IntegratorKind::dormand_prince: return "dopri5";
    case IntegratorKind::rosenbrock2: return "ros2";
  }
  return "?";
}

template <typename T>
std::unique_ptr<Integrator<T>> make_integrator(IntegratorKind kind, MechanismOde<T>& ode,
                                               const IntegratorOptions& options) {
  switch (kind) {
    case IntegratorKind::rk4: return std::make_unique<RungeKutta4Integrator<T>>(ode, options.dt);
    case IntegratorKind::munthe_kaas4: return std::make_unique<MuntheKaas4Integrator<T>>(ode, options.dt);
    case IntegratorKind::dormand_prince: return std::make_unique<DormandPrince54Integrator<T>>(ode, options);
    case IntegratorKind::rosenbrock2:
      if constexpr (std::is_same_v<T, double>) return std::make_unique<Rosenbrock2Integrator>(ode, options.dt);
      else throw Error("the Rosenbrock integrator takes its Jacobian by autodiff and runs in double only");
  }
  throw Error("make_integrator: unknown integrator kind");
}

template class RungeKutta4Integrator<double>;
template class RungeKutta4Integrator<Dual>;
template std::unique_ptr<Integrator<double>> make_integrator(IntegratorKind, MechanismOde<double>&,
                                                             const IntegratorOptions&);
template std::unique_ptr<Integrator<Dual>> make_integrator(IntegratorKind, MechanismOde<Dual>&,
                                                           const IntegratorOptions&);

}  // namespace robodyn
