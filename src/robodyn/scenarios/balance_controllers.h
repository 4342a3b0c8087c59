// The one place that picks a balancing controller by name (`--controller` of `robodyn
// balance`, `balance-controller` and the benchmarks): pd-hold (sim/pd_hold.h, the PD hold of
// the nominal pose with gravity feed-forward) and qp (control/standing_controller.h).
#pragma once

#include <memory>
#include <string>

#include "robodyn/contact/soft_contact.h"
#include "robodyn/control/com_sway.h"
#include "robodyn/sim/controller.h"

namespace robodyn::scenarios {

/// The controllers make_balance_controller accepts, for help texts.
inline constexpr const char* kBalanceControllers = "qp, pd-hold";
/// The momentum-based QP standing controller.
inline constexpr const char* kDefaultBalanceController = "qp";

/// What a run asks of its controller beyond holding the stance.
struct BalanceTargets {
  control::ComSway sway;  ///< a moving CoM reference (the PD hold ignores it)
};

/// The balancing controller called `name`, holding `nominal_state` (the robot in its nominal
/// stance on `contact`); the QP controller's friction pyramids use the contact model's μ.
/// robodyn::Error for an unknown name.
std::unique_ptr<Controller<double>> make_balance_controller(const std::string& name,
                                                            MechanismState<double>& nominal_state,
                                                            const SoftContact& contact,
                                                            const BalanceTargets& targets = {});

}  // namespace robodyn::scenarios
