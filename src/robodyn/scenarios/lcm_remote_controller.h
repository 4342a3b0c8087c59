// The controller in another process, seen from the simulator: a Controller<double> whose
// compute() exchanges one state and one command over LCM (lcm::SimulatorLink). Wrapped in a
// PeriodicController (RemotePeriodicController) it is called once per tick and its τ held
// until the next one — the same zero-order hold and missed-tick checks as any digital
// controller in the simulator.
#pragma once

#include <string>

#include "robodyn/lcm/sim_link.h"
#include "robodyn/sim/controller.h"

namespace robodyn::scenarios {

class LcmRemoteController : public Controller<double> {
 public:
  explicit LcmRemoteController(lcm::SimulatorLink& link) : link_(&link) {}
  /// One tick at t: state out, command in, τ (nv) from the command's law.
  void compute(double t, MechanismState<double>& state, VecX<double>& tau) override;
  bool failed() const override { return failed_; }
  const char* message() const override { return message_.c_str(); }
  /// Wall time of the first tick (it waits for the controller process to start) [s].
  double startup_seconds() const { return startup_s_; }

 private:
  lcm::SimulatorLink* link_;
  double startup_s_ = 0.0;
  long ticks_ = 0;
  bool failed_ = false;
  std::string message_;
};

/// The PeriodicController that ticks an LcmRemoteController; it also reports the remote's
/// failure (a PeriodicController by itself reports only its own missed ticks).
class RemotePeriodicController : public PeriodicController<double> {
 public:
  RemotePeriodicController(double period, LcmRemoteController& remote, int nv)
      : PeriodicController<double>(period, remote, nv), remote_(&remote) {}
  bool failed() const override { return PeriodicController<double>::failed() || remote_->failed(); }
  const char* message() const override {
    return remote_->failed() ? remote_->message() : PeriodicController<double>::message();
  }

 private:
  const LcmRemoteController* remote_;
};

}  // namespace robodyn::scenarios
