// Atlas balancing under the QP standing controller: the controller runs at 300 Hz with
// zero-order hold inside the simulator (the in-process mode of `robodyn balance`), from
// AtlasRobot.jl's nominal pose on soft ground. Prints the CoM height range, the final speed
// and the controller's QP figures.
#include <cstdio>
#include <cstdlib>

#include "robodyn/control/standing_controller.h"
#include "robodyn/dynamics/momentum.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/sim.h"

int main() {
  using namespace robodyn;
  const double duration = std::getenv("ROBODYN_EXAMPLE_SHORT") ? 1.0 : 10.0;
  const Mechanism atlas = mechanism_from_urdf("models/atlas/atlas.urdf", {.floating = true});
  const SoftContact contact(atlas, contact_points_from_collisions(atlas), {HalfSpace::ground()},
                            atlas_contact_model());
  MechanismState<double> state(atlas);
  set_atlas_nominal_configuration(state);  // knees 1.1 rad, pelvis at 0.85 m
  state.resize_s(contact.num_states());
  place_on_ground(state, contact);

  // The controller: CoM PD (weighted), pelvis orientation and feet (hard), upper-body posture.
  control::StandingController balance(atlas, contact.points(), state);
  PeriodicController<double> at_300Hz(1.0 / 300.0, balance, atlas.nv());

  SimulationOptions<double> options;
  options.integrator = IntegratorKind::rk4;
  options.integrator_options.dt = 1.0 / 600.0;
  options.contact = &contact;
  StandingMonitor monitor(state, &contact);
  options.on_sample = [&](double, MechanismState<double>& s) {
    monitor.update(s);
    return true;
  };
  const auto result = simulate(state, duration, &at_300Hz, options);

  const auto& qp = balance.momentum_controller();
  std::printf("%s after %.1f s: CoM height %.4f..%.4f m (target %.4f), |v| = %.1e, foot slip %.2f mm\n",
              simulation_status_name(result.status), result.final_time, monitor.com_height_min(),
              monitor.com_height_max(), balance.com_target().z(), state.v().norm(), 1e3 * monitor.max_foot_slip());
  std::printf("%d control steps, %ld fallbacks, last QP: %d iterations; %.0f× real time\n",
              result.controller_ticks, qp.fallbacks(), qp.qp_iterations(), result.final_time / result.wall_time);
  return result.ok() && qp.fallbacks() == 0 && state.v().norm() < 1e-2 ? 0 : 1;
}
