// Controllers: what the simulated robot's actuators do. A Controller fills τ (nv) from the
// state at every evaluation of the dynamics; a PeriodicController models a digital controller
// at a fixed rate with zero-order hold (RigidBodySim.jl's PeriodicController): the simulator
// stops exactly at every tick t_k = k·Δt (k integer, t_k < final time) and calls tick(), and
// every evaluation in between reuses the held τ. A call outside [t_last, t_last + Δt] means
// a tick was missed (RigidBodySim issue #60) and fails the run.
#pragma once

#include <functional>

#include "robodyn/dynamics/mechanism_state.h"

namespace robodyn {

template <typename T>
using ControlFunction = std::function<void(double t, MechanismState<T>& state, VecX<T>& tau)>;

template <typename T>
class Controller {
 public:
  virtual ~Controller() = default;
  /// τ (nv, zeroed by the caller) for the state at time t [s].
  virtual void compute(double t, MechanismState<T>& state, VecX<T>& tau) = 0;
  /// > 0: a digital controller ticking every period() seconds.
  virtual double period() const { return 0.0; }
  virtual void tick(double /*t*/, MechanismState<T>& /*state*/) {}
  /// Whether the controller saw an inconsistent call sequence (then message() says why).
  virtual bool failed() const { return false; }
  virtual const char* message() const { return ""; }
};

/// A continuous-time controller from a function (called at every evaluation).
template <typename T>
class FunctionController : public Controller<T> {
 public:
  explicit FunctionController(ControlFunction<T> f) : f_(std::move(f)) {}
  void compute(double t, MechanismState<T>& state, VecX<T>& tau) override { f_(t, state, tau); }

 private:
  ControlFunction<T> f_;
};

template <typename T>
class PeriodicController : public Controller<T> {
 public:
  /// `inner` computes τ once per tick; period Δt [s] > 0.
  PeriodicController(double period, Controller<T>& inner, int nv)
      : period_(period), inner_(&inner), held_(VecX<T>::Zero(nv)) {}

  double period() const override { return period_; }
  void tick(double t, MechanismState<T>& state) override {
    held_.setZero();
    inner_->compute(t, state, held_);
    last_tick_ = t;
    ++num_ticks_;
  }
  void compute(double t, MechanismState<T>& /*state*/, VecX<T>& tau) override {
    const double slack = 1e-9 * (1.0 + std::abs(t));
    if (num_ticks_ == 0 || t < last_tick_ - slack || t > last_tick_ + period_ + slack) failed_ = true;
    tau = held_;
  }
  bool failed() const override { return failed_; }
  const char* message() const override {
    return failed_ ? "periodic controller evaluated outside its current period (a tick was missed)" : "";
  }

  int num_ticks() const { return num_ticks_; }
  double last_tick_time() const { return last_tick_; }
  const VecX<T>& held_torque() const { return held_; }

 private:
  double period_;
  Controller<T>* inner_;
  VecX<T> held_;
  double last_tick_ = 0.0;
  int num_ticks_ = 0;
  bool failed_ = false;
};

}  // namespace robodyn
