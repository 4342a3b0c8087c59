// A digital controller at 300 Hz with zero-order hold on the Acrobot, integrated with the
// adaptive Dormand–Prince 5(4) method: the simulator lands exactly on every tick, so the
// controller runs once per period however large the adaptive steps want to be. Also shows
// autodiff through a whole simulation: the sensitivity of the final elbow angle to the initial
// shoulder angle, from one run with the Dual scalar.
#include <cmath>
#include <iostream>

#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/sim.h"

int main() {
  using namespace robodyn;
  const Mechanism acrobot = mechanism_from_urdf("models/rbd_test_urdf/Acrobot.urdf");

  int ticks = 0;
  FunctionController<double> pd([&](double, MechanismState<double>& s, VecX<double>& tau) {
    ++ticks;
    tau = -20.0 * s.q() - 2.0 * s.v();  // PD to the hanging pose
  });
  PeriodicController<double> digital(1.0 / 300.0, pd, acrobot.nv());

  MechanismState<double> state(acrobot);
  state.mutable_q() << 0.4, 0.5;
  SimulationOptions<double> options;
  options.integrator = IntegratorKind::dormand_prince;
  options.integrator_options.abs_tol = options.integrator_options.rel_tol = 1e-8;
  const auto result = simulate<double>(state, 1.0, &digital, options);
  std::cout << "300 Hz controller over 1 s: " << ticks << " ticks, " << result.steps << " steps ("
            << result.rejected_steps << " rejected), final q = " << state.q().transpose() << "\n";

  // The same motion without control, differentiated with respect to the initial shoulder angle.
  MechanismState<Dual> dual(acrobot);
  VecX<Dual> q0(2);
  q0 << Dual(0.4, 1.0), Dual(0.5, 0.0);
  dual.set_q(q0);
  SimulationOptions<Dual> dual_options;
  dual_options.integrator_options.dt = 1e-3;  // Munthe-Kaas RK4 (the default)
  simulate<Dual>(dual, 1.0, nullptr, dual_options);
  std::cout << "elbow angle after 1 s: " << dual.q()[1].v << " rad, d/d(shoulder angle at 0) = "
            << dual.q()[1].d << "\n";
  return ticks == 300 && result.ok() && std::isfinite(dual.q()[1].d) ? 0 : 1;
}
