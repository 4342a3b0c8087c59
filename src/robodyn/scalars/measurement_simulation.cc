// The simulation parts instantiated for robodyn::Measurement: forward dynamics (ABA), soft
// contact, the simulator's ODE and the RK4 integrator.
#include "robodyn/contact/soft_contact_impl.h"
#include "robodyn/dynamics/articulated_body_impl.h"
#include "robodyn/scalars/measurement_dynamics.h"
#include "robodyn/sim/mechanism_ode_impl.h"
#include "robodyn/sim/runge_kutta4_impl.h"

namespace robodyn {

using M = Measurement;
template void forward_dynamics_aba(MechanismState<M>&, DynamicsResult<M>&, const VecX<M>&,
                                   std::type_identity_t<ExternalWrenches<M>>);
template int SoftContact::compute(MechanismState<M>&, std::span<Force<M>>, std::type_identity_t<Eigen::Ref<VecX<M>>>) const;
template class MechanismOde<M>;
template class RungeKutta4Integrator<M>;

}  // namespace robodyn
