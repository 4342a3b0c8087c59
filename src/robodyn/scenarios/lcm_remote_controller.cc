#include "robodyn/scenarios/lcm_remote_controller.h"

#include <chrono>

namespace robodyn::scenarios {

void LcmRemoteController::compute(double t, MechanismState<double>& state, VecX<double>& tau) {
  const auto start = std::chrono::steady_clock::now();
  if (!link_->tick(t, state, tau)) {
    failed_ = true;
    message_ = link_->message();
  }
  if (ticks_++ == 0)
    startup_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace robodyn::scenarios
