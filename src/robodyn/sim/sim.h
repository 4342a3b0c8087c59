// The sim module's map (docs/design.md#module-habits).
//
// ODE:          MechanismOde<T> — x = [q; v; s] → ẋ with contact wrenches and a controller.
// Controllers:  Controller<T>, FunctionController<T>, PeriodicController<T> (zero-order hold).
// Integrators:  RungeKutta4Integrator, MuntheKaas4Integrator, DormandPrince54Integrator,
//               Rosenbrock2Integrator (stiff, autodiff Jacobian);
//               make_integrator(kind, ode, options), integrator_kind_from_name.
// Standing:     PdHoldController, make_pd_hold (PD + stance feed-forward),
//               set_atlas_nominal_configuration, place_on_ground.
// Ground:       contact_from_model (points and/or collision shapes), lowest_contact.
// Simulation:   simulate(state, final_time, controller, options) → SimulationResult
//               (Trajectory t, q, v, s; status and message; steps; wall time).
// Recording:    TrajectoryWriter, write_trajectory, read_trajectory (CSV / JSON lines).
#pragma once

#include "robodyn/sim/controller.h"
#include "robodyn/sim/dormand_prince.h"
#include "robodyn/sim/ground_contact.h"
#include "robodyn/sim/integrator.h"
#include "robodyn/sim/mechanism_ode.h"
#include "robodyn/sim/munthe_kaas.h"
#include "robodyn/sim/rosenbrock.h"
#include "robodyn/sim/runge_kutta4.h"
#include "robodyn/sim/simulate.h"
#include "robodyn/sim/pd_hold.h"
#include "robodyn/sim/standing.h"
#include "robodyn/sim/strandbeest.h"
#include "robodyn/sim/recording.h"
