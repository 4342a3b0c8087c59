// Python-facing wrappers of the contact and simulation types (shared by sim.cc and
// qp_control.cc).
#pragma once
#include "bindings.h"
#include "robodyn/contact/soft_contact.h"
#include "robodyn/sim/controller.h"

namespace robodyn::python {

/// A SoftContact with its Mechanism kept alive.
struct ContactPy {
  MechanismPtr mechanism;
  std::unique_ptr<SoftContact> contact;
};

/// A controller whose compute() calls a Python function f(t, state, tau).
class FunctionControllerPy : public Controller<double> {
 public:
  FunctionControllerPy(MechanismPtr m, py::function f);
  void compute(double t, MechanismState<double>& state, VecX<double>& tau) override;

 private:
  MechanismPtr mechanism_;
  py::function f_;
  std::shared_ptr<State> borrowed_;
};

/// Records the wall time of every compute() of the controller it wraps (preallocated).
class TimedController : public Controller<double> {
 public:
  TimedController(std::shared_ptr<Controller<double>> inner, int capacity) : inner_(std::move(inner)) {
    durations_.reserve(capacity);
  }
  void compute(double t, MechanismState<double>& state, VecX<double>& tau) override;
  double period() const override { return inner_->period(); }
  void tick(double t, MechanismState<double>& state) override { inner_->tick(t, state); }
  bool failed() const override { return inner_->failed(); }
  const char* message() const override { return inner_->message(); }
  const std::vector<double>& durations() const { return durations_; }

 private:
  std::shared_ptr<Controller<double>> inner_;
  std::vector<double> durations_;
};

struct SimResultPy {
  VecX<double> t;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> q, v, s;
  std::string status, message;
  double final_time = 0, wall_time = 0;
  long steps = 0, evaluations = 0;
  int controller_ticks = 0;
};

}  // namespace robodyn::python
