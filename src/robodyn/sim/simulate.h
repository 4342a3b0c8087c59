// simulate(): integrates a mechanism with soft contact under a controller from the given state
// to `final_time`, sampling a trajectory (t, q, v, s) at a fixed interval (RBD.jl's simulate,
// RigidBodySim.jl's ODEProblem + solve + callbacks).
//  - Steps are shortened to land exactly on samples and on a PeriodicController's ticks
//    t_k = k·Δt < final_time, so a digital controller ticks exactly once per period. With a
//    fixed-step method the sample interval is rounded to a whole number of steps.
//  - After every accepted step: friction states of pairs out of contact are reset; with
//    rk4/dopri5, quaternions further than 1e-10 from unit norm are renormalized.
//  - A non-finite state or a speed above max_speed stops the run with status `diverged` and a
//    message naming the time and the coordinate; the trajectory so far and the last good
//    state are kept. Nothing throws after set-up.
//  - Stop conditions (events): after every accepted step each StopCondition's g(t, state) is
//    evaluated; where it changes sign (in its direction) the crossing time is located to
//    `event_time_tolerance` and the run ends there with status `stopped_by_event`, the state
//    at the event (on the side where g has crossed) being the trajectory's last sample. With
//    dense output (dopri5) the crossing is found on the step's interpolant (cubic Hermite,
//    third order in the step); with fixed-step methods the last step is re-integrated from
//    its start with shorter steps, so the event state is the method's own solution at that
//    time (its usual local error), not an interpolation. Roots are bracketed by the Illinois
//    variant of regula falsi; a sign change and back within one step is not seen.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "robodyn/sim/integrator.h"

namespace robodyn {

enum class SimulationStatus {
  completed,
  diverged,
  controller_failure,
  step_failure,
  stopped_by_callback,
  stopped_by_event,  ///< a StopCondition fired (the message names it and its time)
  interrupted        ///< SIGINT/SIGTERM (robodyn/common/interrupt.h) ended the run at a step boundary
};
const char* simulation_status_name(SimulationStatus status);

template <typename T>
struct Trajectory {
  std::vector<double> t;        ///< sample times [s]
  std::vector<VecX<T>> q, v, s;  ///< coordinates at each sample (nq, nv, ns)
  int size() const { return static_cast<int>(t.size()); }
};

/// A terminal event: the run stops where g(t, state) changes sign.
template <typename T>
struct StopCondition {
  enum class Direction { any, falling, rising };  ///< falling: from g > 0 to g ≤ 0
  std::string name;                               ///< named in the result's message
  std::function<double(double t, MechanismState<T>& state)> g;
  Direction direction = Direction::any;
};

template <typename T>
struct SimulationOptions {
  IntegratorKind integrator = IntegratorKind::munthe_kaas4;
  IntegratorOptions integrator_options;
  const SoftContact* contact = nullptr;  ///< soft contact (points, half-spaces, law) or none
  double sample_interval = 0.01;        ///< trajectory sampling [s]; 0: every step
  bool record = true;                   ///< keep the trajectory (false: only the final state)
  bool renormalize_quaternions = true;  ///< rk4 / dopri5 only (mk4 keeps them unit)
  double max_speed = 1e4;               ///< any |v_i| above this counts as divergence
  double realtime_rate = 0.0;           ///< > 0: never faster than rate × wall clock
  /// Called at every sample with the state there; returning false stops the run.
  std::function<bool(double t, MechanismState<T>& state)> on_sample;
  /// Checked after every accepted step; the earliest crossing ends the run.
  std::vector<StopCondition<T>> stop_conditions;
  double event_time_tolerance = 1e-9;  ///< width of the final bracket around a crossing [s]
  /// Stop at the next step boundary once SIGINT/SIGTERM arrived (robodyn/common/interrupt.h):
  /// the run ends with status `interrupted` and everything sampled so far.
  bool honour_interrupts = true;
};

template <typename T>
struct SimulationResult {
  Trajectory<T> trajectory;
  SimulationStatus status = SimulationStatus::completed;
  std::string message;         ///< empty when completed
  double final_time = 0.0;     ///< time reached [s]
  long steps = 0;              ///< accepted steps
  long rejected_steps = 0;     ///< adaptive error-control rejections
  long evaluations = 0;        ///< dynamics evaluations
  int controller_ticks = 0;    ///< periodic controller ticks
  double wall_time = 0.0;      ///< [s]
  int event = -1;              ///< index of the stop condition that ended the run, or −1
  bool ok() const { return status == SimulationStatus::completed; }
};

/// Simulates from `state` (q, v, s; s is resized to the contact's states if needed) for
/// `final_time` seconds; `state` holds the final (or last good) state afterwards.
/// `controller` may be null (zero torque).
template <typename T>
SimulationResult<T> simulate(MechanismState<T>& state, double final_time, Controller<T>* controller,
                             const SimulationOptions<T>& options);

extern template SimulationResult<double> simulate(MechanismState<double>&, double, Controller<double>*,
                                                  const SimulationOptions<double>&);
extern template SimulationResult<Dual> simulate(MechanismState<Dual>&, double, Controller<Dual>*,
                                                const SimulationOptions<Dual>&);

}  // namespace robodyn
