// RungeKutta4Integrator (runge_kutta4.h) and the integrator factory; instantiated for double
// and Dual.
#include "robodyn/sim/runge_kutta4_impl.h"

#include <type_traits>

#include "robodyn/common/error.h"
#include "robodyn/sim/dormand_prince.h"
#include "robodyn/sim/munthe_kaas.h"
#include "robodyn/sim/rosenbrock.h"

namespace robodyn {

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
