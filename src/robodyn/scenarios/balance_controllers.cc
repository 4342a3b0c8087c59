// Add a controller here and to kBalanceControllers (balance_controllers.h).
#include "robodyn/scenarios/balance_controllers.h"

#include "robodyn/common/error.h"
#include "robodyn/control/standing_controller.h"
#include "robodyn/sim/pd_hold.h"

namespace robodyn::scenarios {

std::unique_ptr<Controller<double>> make_balance_controller(const std::string& name,
                                                            MechanismState<double>& nominal_state,
                                                            const SoftContact& contact,
                                                            const BalanceTargets& targets) {
  if (name == "pd-hold")
    return std::make_unique<PdHoldController>(make_pd_hold(nominal_state, &contact));
  if (name == "qp") {
    control::StandingControllerOptions options;
    // The pyramids are inscribed in the simulated Coulomb cone, so planned forces never slip.
    options.mu = contact.model().friction.mu;
    options.sway = targets.sway;
    return std::make_unique<control::StandingController>(nominal_state.mechanism(),
                                                         contact.points(), nominal_state, options);
  }
  throw Error("--controller '" + name + "'; expected one of: " + kBalanceControllers);
}

}  // namespace robodyn::scenarios
