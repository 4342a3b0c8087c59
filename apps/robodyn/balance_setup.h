// Shared by `robodyn balance`, `sim-server` and `balance-controller`: the Atlas scene, the
// ONE place that picks the balancing controller by name (pd-hold; qp = the control module's
// StandingController), and the simulator side of a balancing run (in-process, or over LCM
// with the controller in another process).
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "robodyn/contact/soft_contact.h"
#include "robodyn/model/mechanism.h"
#include "robodyn/sim/controller.h"

namespace robodyn::cli {

/// The controllers `--controller` accepts, for help texts.
inline constexpr const char* kBalanceControllers = "qp, pd-hold";
/// The momentum-based QP standing controller (control/standing_controller.h).
inline constexpr const char* kDefaultBalanceController = "qp";

/// The balancing controller called `name`, holding `nominal_state` (Atlas in its nominal
/// stance on `contact`). robodyn::Error for an unknown name.
std::unique_ptr<Controller<double>> make_balance_controller(const std::string& name,
                                                            MechanismState<double>& nominal_state,
                                                            const SoftContact& contact);

/// Atlas floating on flat ground: its 12 foot points, atlas_contact_model(), the nominal
/// configuration (AtlasRobot.jl's) placed on the ground at rest. Not movable (the contact
/// and state point at the mechanism).
struct AtlasScene {
  explicit AtlasScene(const std::string& urdf);
  AtlasScene(const AtlasScene&) = delete;
  AtlasScene& operator=(const AtlasScene&) = delete;
  Mechanism mechanism;
  SoftContact contact;
  MechanismState<double> state;  ///< the initial state (s sized for the contact)
};

/// models/atlas/atlas.urdf under the working directory, else next to the executable's
/// build or install tree; robodyn::Error naming the places tried.
std::string default_atlas_urdf();

struct BalanceRunOptions {
  std::string urdf;                  ///< empty: default_atlas_urdf()
  std::string controller = kDefaultBalanceController;
  double duration = 10.0;            ///< [s]
  double rate = 300.0;               ///< controller ticks [Hz]
  double dt = 0.0;                   ///< RK4 step [s]; 0: half a controller period
  std::string lcm_url;               ///< empty: the controller runs in this process
  bool spawn_controller = false;     ///< with lcm_url: fork/exec `robodyn balance-controller`
  bool private_network = false;      ///< create LCM and the controller inside a private network
                                     ///< namespace (lcm::PrivateMulticastNetwork), then leave it
  double timeout_ms = 50.0;          ///< watchdog: wait per tick for the command
  double push = 0.0;                 ///< horizontal push on the pelvis [N] (along +x)
  double push_time = 1.0;            ///< [s]
  double push_duration = 0.1;        ///< [s]
  bool view = false;
  int port = -1;
  double linger = 0.0;               ///< with view: keep serving afterwards [s] (−1: until Ctrl-C)
  double realtime = 0.0;             ///< pace to this multiple of real time (0: as fast as possible)
  bool quiet = false;                ///< no progress/viewer lines on stdout (JSON mode)
  int rt_priority = 0;               ///< > 0: SCHED_FIFO at this priority (this and the controller process)
  int cpu = -1;                      ///< ≥ 0: pin this and the controller process to this CPU
  std::string cycle_log;             ///< non-empty: write every control-cycle time [µs] here, one a line
};

/// Best effort: SCHED_FIFO at `priority` for this process (inherited by children); prints a
/// warning and carries on at normal priority where that is not permitted.
void set_realtime_priority(int priority);
/// Best effort: pins this process (and its children) to `cpu` (< 0: no change). In lock step
/// the two processes never run at once, so sharing one CPU keeps the hand-over cache-warm and
/// on the same run queue (measured in docs/lcm.md).
void pin_to_cpu(int cpu);

/// Runs the simulation side and returns the JSON summary (com_height_*, final_speed,
/// max_foot_slip, control_cycle_us, deadline_misses, late_commands, real_time_factor,
/// status, …). Throws robodyn::Error for set-up failures only.
nlohmann::json run_balance(const BalanceRunOptions& options);

}  // namespace robodyn::cli
