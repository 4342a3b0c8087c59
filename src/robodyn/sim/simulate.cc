// simulate() (simulate.h), instantiated for double and Dual.
#include "robodyn/sim/simulate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <thread>
#include <type_traits>

#include "robodyn/common/error.h"
#include "robodyn/common/interrupt.h"
#include "robodyn/common/option_checks.h"
#include "robodyn/dynamics/singular_joint.h"
#include "robodyn/sim/rosenbrock.h"

namespace robodyn {

const char* simulation_status_name(SimulationStatus status) {
  switch (status) {
    case SimulationStatus::completed: return "completed";
    case SimulationStatus::diverged: return "diverged";
    case SimulationStatus::controller_failure: return "controller_failure";
    case SimulationStatus::step_failure: return "step_failure";
    case SimulationStatus::stopped_by_callback: return "stopped_by_callback";
    case SimulationStatus::stopped_by_event: return "stopped_by_event";
    case SimulationStatus::interrupted: return "interrupted";
  }
  return "?";
}

namespace {

// Refuses runs that could not finish: more fixed steps, controller ticks or samples than
// OptionLimits::max_steps (a step of 1e-300 s, a rate of 1e12 Hz).
template <typename T>
void check_run_budget(const SimulationOptions<T>& options, double final_time, bool adaptive, double period) {
  if (!std::isfinite(final_time) || final_time < 0)
    throw Error("simulate: the duration " + std::to_string(final_time) + " s is not a finite non-negative time");
  std::string error;
  if (!adaptive) error = check_step_count("the step", options.integrator_options.dt, final_time);
  if (error.empty() && period > 0) error = check_step_count("the controller period", period, final_time);
  if (error.empty() && options.record && options.sample_interval > 0)
    error = check_step_count("the sample interval", options.sample_interval, final_time);
  if (!error.empty()) throw Error("simulate: " + error);
}

// The first coordinate of x that is non-finite or a velocity above max_speed, or −1.
template <typename T>
int first_bad_coordinate(const VecX<T>& x, int nq, int nv, double max_speed) {
  for (int i = 0; i < static_cast<int>(x.size()); ++i) {
    const double xi = value_of(x[i]);
    if (!std::isfinite(xi)) return i;
    if (i >= nq && i < nq + nv && std::abs(xi) > max_speed) return i;
  }
  return -1;
}

template <typename T>
bool renormalize(const Mechanism& m, VecX<T>& x) {
  using std::sqrt;
  bool changed = false;
  for (const Joint& j : m.joints()) {
    if (j.type != JointType::floating && j.type != JointType::spherical) continue;
    const T n = sqrt(x.template segment<4>(j.q_index).squaredNorm());
    if (std::abs(value_of(n) - 1.0) > 1e-10) {
      x.template segment<4>(j.q_index) /= n;
      changed = true;
    }
  }
  return changed;
}

// Whether g went from a to b across zero in the condition's direction (a = 0 is not armed yet).
template <typename T>
bool crossed(const StopCondition<T>& c, double a, double b) {
  using D = typename StopCondition<T>::Direction;
  if (a == 0 || std::isnan(a) || std::isnan(b)) return false;
  if (a > 0) return b <= 0 && c.direction != D::rising;
  return b >= 0 && c.direction != D::falling;
}

}  // namespace

template <typename T>
SimulationResult<T> simulate(MechanismState<T>& state, double final_time, Controller<T>* controller,
                             const SimulationOptions<T>& options) {
  const Mechanism& m = state.mechanism();
  if (!(final_time >= 0) || !std::isfinite(final_time))
    throw Error("simulate: final time must be finite and >= 0 (got " + std::to_string(final_time) + ")");
  if (!(options.sample_interval >= 0)) throw Error("simulate: sample interval must be >= 0");
  MechanismOde<T> ode(m, options.contact, controller);
  if (state.s().size() != ode.ns()) state.resize_s(ode.ns());
  auto integrator = make_integrator(options.integrator, ode, options.integrator_options);
  if constexpr (std::is_same_v<T, double>) {
    if (auto* ros = dynamic_cast<Rosenbrock2Integrator*>(integrator.get())) {
      if (options.integrator_options.jacobian_reuse > 0) ros->set_jacobian_reuse(options.integrator_options.jacobian_reuse);
      ros->set_controller_jacobian(options.integrator_options.controller_jacobian);
      if (options.integrator_options.rosenbrock_adaptive) ros->set_error_control(options.integrator_options);
    }
  }
  const int nq = ode.nq(), nv = ode.nv(), ns = ode.ns();
  VecX<T> x(ode.nx()), x_prev(ode.nx());
  x.head(nq) = state.q();
  x.segment(nq, nv) = state.v();
  x.tail(ns) = state.s();

  SimulationResult<T> out;
  Trajectory<T>& traj = out.trajectory;
  // Fixed-step methods sample at the nearest whole number of steps, so that samples never cut
  // a step short (a shortened step is a different, possibly less stable, discretization).
  double sample = options.sample_interval;
  const bool adaptive = options.integrator == IntegratorKind::dormand_prince ||
                        (options.integrator == IntegratorKind::rosenbrock2 && options.integrator_options.rosenbrock_adaptive);
  check_run_budget(options, final_time, adaptive, controller ? controller->period() : 0.0);
  if (sample > 0 && !adaptive) {
    const double dt = options.integrator_options.dt;
    sample = std::max(1.0, std::round(sample / dt)) * dt;
  }
  if (options.record && sample > 0) {
    const std::size_t n = static_cast<std::size_t>(final_time / sample) + 2;
    traj.t.reserve(n);
    traj.q.reserve(n);
    traj.v.reserve(n);
    traj.s.reserve(n);
  }
  const auto wall0 = std::chrono::steady_clock::now();
  double t = 0.0;
  bool stopped = false;
  double last_record = -1.0;
  auto record = [&](double time, const VecX<T>& xs) {
    last_record = time;
    if (options.record) {
      traj.t.push_back(time);
      traj.q.push_back(xs.head(nq));
      traj.v.push_back(xs.segment(nq, nv));
      traj.s.push_back(xs.tail(ns));
    }
    if (options.on_sample) {
      state.set_q(xs.head(nq));
      state.set_v(xs.segment(nq, nv));
      state.set_s(xs.tail(ns));
      if (!options.on_sample(time, state)) stopped = true;
    }
  };
  // With dense output the samples are interpolated and do not shorten the steps.
  const bool dense = sample > 0 && integrator->has_dense_output();
  VecX<T> x_dense(ode.nx());
  const double period = controller ? controller->period() : 0.0;
  long next_tick = 0, next_sample = 1;
  auto tick = [&](double time) {
    ode.set_state(x);
    controller->tick(time, ode.state());
    integrator->invalidate();
    ++out.controller_ticks;
    ++next_tick;
  };
  // Stop conditions: g at the start of the current step, and a state to evaluate them on (the
  // ODE's own working state belongs to the integrator).
  const auto& events = options.stop_conditions;
  for (const StopCondition<T>& c : events)
    if (!c.g) throw Error("simulate: stop condition '" + c.name + "' has no function");
  if (!(options.event_time_tolerance > 0)) throw Error("simulate: the event time tolerance must be > 0");
  std::vector<double> g_prev(events.size()), g_new(events.size());
  MechanismState<T> event_state(m);
  event_state.resize_s(ns);
  VecX<T> x_event(ode.nx());
  auto g_at = [&](std::size_t i, double time, const VecX<T>& xs) {
    event_state.set_q(xs.head(nq));
    event_state.set_v(xs.segment(nq, nv));
    event_state.set_s(xs.tail(ns));
    return events[i].g(time, event_state);
  };
  for (std::size_t i = 0; i < events.size(); ++i) g_prev[i] = g_at(i, 0.0, x);
  // The state at `time` within the step just taken from (t, x_prev): the interpolant, or the
  // step re-taken with a shorter length (a fixed-step method's own solution there).
  const bool quaternions_unit_by_method = options.integrator == IntegratorKind::munthe_kaas4;
  auto state_within_step = [&](double t0, double time, VecX<T>& xs) {
    if (integrator->has_dense_output()) {
      integrator->interpolate(time, xs);
      renormalize(m, xs);
    } else {
      xs = x_prev;
      integrator->invalidate();
      // An adaptive method without dense output may take more than one step to get there.
      for (double tc = t0; tc < time - 1e-15 * (1.0 + time);) {
        const double h = integrator->step(tc, xs, time - tc);
        if (h <= 0) break;
        tc = std::abs(tc + h - time) <= 1e-15 * (1.0 + time) ? time : tc + h;
      }
      if (!quaternions_unit_by_method) renormalize(m, xs);
    }
  };
  // Illinois regula falsi on [t0, t1] with g_a, g_b of opposite sides; falls back to bisection
  // when an iterate fails to halve the bracket. Returns the right end (where g has crossed).
  auto locate = [&](std::size_t i, double t0, double t1, double ga, double gb) {
    const double tol = options.event_time_tolerance;
    double a = t0, b = t1;
    int side = 0;
    bool bisect = false;
    for (int it = 0; it < 200 && b - a > tol; ++it) {
      const double width = b - a;
      double c = bisect ? 0.5 * (a + b) : b - gb * (b - a) / (gb - ga);
      const double margin = std::min(0.25 * tol, 0.25 * width);
      if (!std::isfinite(c)) c = 0.5 * (a + b);
      c = std::clamp(c, a + margin, b - margin);
      state_within_step(t0, c, x_event);
      const double gc = g_at(i, c, x_event);
      if (crossed(events[i], ga, gc)) {
        b = c;
        gb = gc;
        if (side == -1) ga *= 0.5;
        side = -1;
      } else {
        a = c;
        ga = gc;
        if (side == 1) gb *= 0.5;
        side = 1;
      }
      bisect = b - a > 0.5 * width;
    }
    return b;
  };
  record(0.0, x);
  const double eps = 1e-12 * (1.0 + final_time);
  if (period > 0 && final_time > eps) tick(0.0);
  const bool may_renormalize = options.renormalize_quaternions && options.integrator != IntegratorKind::munthe_kaas4;
  while (!stopped && t < final_time - eps) {
    if (options.honour_interrupts && interrupt_requested()) {
      out.status = SimulationStatus::interrupted;
      out.message = "interrupted at t = " + std::to_string(t) + " s (the state and samples up to there are kept)";
      break;
    }
    double target = final_time;
    if (period > 0) target = std::min(target, next_tick * period);
    if (sample > 0 && !dense) target = std::min(target, next_sample * sample);
    x_prev = x;
    double h = 0;
    try {
      h = integrator->step(t, x, target - t);
    } catch (const SingularJointError& e) {
      // At the first step the model itself is singular: the caller's error. Later, a state
      // that has run away (a fall, an explosive controller) made the articulated inertia
      // numerically singular: the run diverged, and says where.
      if (t <= 0) throw;
      out.status = SimulationStatus::diverged;
      out.message = "simulation diverged at t = " + std::to_string(t) + " s: " + e.what() +
                    "; last good state kept";
      x = x_prev;
      break;
    }
    if (h <= 0) {
      if (ode.non_finite_torque_index() >= 0) {
        std::ostringstream msg;
        msg << "controller failure at t = " << ode.non_finite_torque_time() << " s: the controller asked for a "
            << "non-finite torque on " << m.v_names()[ode.non_finite_torque_index()] << " ("
            << (std::isnan(ode.non_finite_torque_value()) ? "NaN" : ode.non_finite_torque_value() > 0 ? "+inf" : "-inf")
            << "); the actuators reject it (a huge gain?); last good state kept at t = " << t << " s";
        out.status = SimulationStatus::controller_failure;
        out.message = msg.str();
      } else if (controller && controller->failed()) {
        out.status = SimulationStatus::controller_failure;
        out.message = std::string("controller failure at t = ") + std::to_string(t) + " s: " + controller->message();
      } else {
        out.status = SimulationStatus::step_failure;
        out.message = "step size fell below the minimum at t = " + std::to_string(t) + " s (stiff or diverging)";
      }
      x = x_prev;
      break;
    }
    double t_new = t + h;
    if (std::abs(t_new - target) <= eps) t_new = target;
    const int bad = first_bad_coordinate(x, nq, nv, options.max_speed);
    if (bad >= 0) {
      std::ostringstream msg;
      const double value = value_of(x[bad]);
      msg << "simulation diverged at t = " << t_new << " s: ";
      if (bad < nq) msg << "position " << m.q_names()[bad];
      else if (bad < nq + nv) msg << "velocity " << m.v_names()[bad - nq];
      else msg << "contact state " << bad - nq - nv;
      msg << " = " << value << (std::isfinite(value) ? " exceeds the speed limit" : " is not finite")
          << "; last good state kept at t = " << t << " s (try a smaller step)";
      out.status = SimulationStatus::diverged;
      out.message = msg.str();
      x = x_prev;
      break;
    }
    bool event_stop = false;
    if (!events.empty()) {
      double t_fire = t_new;
      for (std::size_t i = 0; i < events.size(); ++i) {
        g_new[i] = g_at(i, t_new, x);
        if (!crossed(events[i], g_prev[i], g_new[i])) continue;
        const double ti = locate(i, t, t_new, g_prev[i], g_new[i]);
        if (out.event < 0 || ti < t_fire) {
          out.event = static_cast<int>(i);
          t_fire = ti;
        }
      }
      if (out.event >= 0) {
        if (t_fire < t_new) {
          state_within_step(t, t_fire, x_event);
          x = x_event;
          t_new = t_fire;
        }
        event_stop = true;
        std::ostringstream msg;
        msg.precision(9);
        msg << "stopped by event '" << events[out.event].name << "' at t = " << t_new << " s (located to "
            << options.event_time_tolerance << " s)";
        out.status = SimulationStatus::stopped_by_event;
        out.message = msg.str();
      } else {
        g_prev = g_new;
      }
    }
    if (options.contact) {
      ode.set_state(x);
      options.contact->reset_separated_states(ode.state());
      x.tail(ns) = ode.state().s();
    }
    if (may_renormalize && renormalize(m, x)) integrator->invalidate();
    t = t_new;
    ++out.steps;
    if (!event_stop && period > 0 && t >= next_tick * period - eps && t < final_time - eps) tick(t);
    if (dense) {
      for (; !stopped && next_sample * sample <= t + eps; ++next_sample) {
        const double ts = std::min(next_sample * sample, t);
        integrator->interpolate(ts, x_dense);
        if (may_renormalize || options.integrator == IntegratorKind::munthe_kaas4) renormalize(m, x_dense);
        record(ts, x_dense);
      }
    } else if (sample == 0 || t >= next_sample * sample - eps) {
      record(t, x);
      if (sample > 0) ++next_sample;
    }
    if (event_stop) {
      if (last_record != t) record(t, x);
      break;
    }
    if (options.realtime_rate > 0) {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      const double ahead = t / options.realtime_rate - wall;
      if (ahead > 1e-3) std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
    }
  }
  if (stopped && out.status == SimulationStatus::completed) {
    out.status = SimulationStatus::stopped_by_callback;
    out.message = "stopped by the sample callback at t = " + std::to_string(t) + " s";
  }
  if (options.record && (traj.t.empty() || traj.t.back() != t)) {
    traj.t.push_back(t);
    traj.q.push_back(x.head(nq));
    traj.v.push_back(x.segment(nq, nv));
    traj.s.push_back(x.tail(ns));
  }
  state.set_q(x.head(nq));
  state.set_v(x.segment(nq, nv));
  state.set_s(x.tail(ns));
  out.final_time = t;
  out.evaluations = ode.evaluations();
  out.rejected_steps = integrator->rejected_steps();
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return out;
}

template SimulationResult<double> simulate(MechanismState<double>&, double, Controller<double>*,
                                           const SimulationOptions<double>&);
template SimulationResult<Dual> simulate(MechanismState<Dual>&, double, Controller<Dual>*,
                                         const SimulationOptions<Dual>&);

}  // namespace robodyn
