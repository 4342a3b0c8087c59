// Channel names of the lock-step protocol (HumanoidLCMSim.jl's, plus a stop message).
#pragma once

namespace robodyn::lcm {

inline constexpr const char* kStateChannel = "EST_ROBOT_STATE";   ///< sim → controller, robot_state_t
inline constexpr const char* kCommandChannel = "ATLAS_COMMAND";   ///< controller → sim, atlas_command_t
inline constexpr const char* kStopChannel = "ROBODYN_STOP";       ///< sim → controller, utime_t: exit

}  // namespace robodyn::lcm
