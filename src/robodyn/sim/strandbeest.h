// The Strandbeest walking set-up (the paper's Fig. 3, after StrandbeestRobot.jl): its 12 feet
// as soft contact points, a start configuration with the loops closed and the lowest foot on
// the ground, and the crank motor τ = −k (v − ω*).
#pragma once

#include <vector>

#include "robodyn/contact/soft_contact.h"
#include "robodyn/sim/controller.h"

namespace robodyn {

/// The foot point (0, 0, 0.49) of every `*bars_g_h_i` body (12 on the Strandbeest).
std::vector<ContactPoint> strandbeest_feet(const Mechanism& mechanism);

/// Every limited one-coordinate joint at the middle of its range (from the zero configuration
/// the loops close with the legs folded upward), loops closed to 1e-9, then the floating base
/// lowered so the lowest foot touches z = 0; v = 0. robodyn::Error if the loops do not close.
void set_strandbeest_start_configuration(MechanismState<double>& state, const std::vector<ContactPoint>& feet);

/// τ_crank = −gain (v_crank − speed) on joint `joint_crossbar_crank`, nothing elsewhere.
FunctionController<double> strandbeest_crank_motor(const Mechanism& mechanism, double speed = 2.0,
                                                   double gain = 10.0);

}  // namespace robodyn
