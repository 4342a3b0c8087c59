// A batch scenario as plain data, and what its run reports: everything one balancing run of a
// batch needs (model, initial state, controller and its parameters, push, contact law,
// duration, integrator), so that sweeps, Monte-Carlo studies and Python dictionaries map to
// it field by field (docs/batch.md lists the fields and their defaults).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "robodyn/contact/contact_model.h"
#include "robodyn/sim/simulate.h"

namespace robodyn::batch {

/// The balancing controller and its parameters. Two scenarios with equal settings share one
/// controller inside a worker (the controller is built once and reset between runs).
struct ControllerSettings {
  /// "qp" (momentum-based QP standing controller), "pd-hold" or "none" (zero torque: a
  /// passive run, e.g. a Monte-Carlo over initial states; no ticks, so the steps are plain
  /// simulate()'s)
  std::string name = "qp";
  double rate = 300.0;      ///< controller ticks [Hz]
  // qp only (control/standing_controller.h has their meaning):
  double com_kp = 10.0;         ///< centre-of-mass PD stiffness [1/s²], critically damped
  double pelvis_kp = 20.0;      ///< pelvis orientation PD stiffness [1/s²], critically damped
  double posture_kp = 100.0;    ///< upper-body joint PD [1/s²]
  double posture_kd = 20.0;     ///< [1/s]
  double mu = 0.8;              ///< friction coefficient the QP assumes [-]
  std::string pelvis = "pelvis";
  std::vector<std::string> feet = {"l_foot", "r_foot"};
  // pd-hold only (sim/pd_hold.h):
  double pd_frequency = 25.0;  ///< closed-loop natural frequency [rad/s]
  bool operator==(const ControllerSettings&) const = default;
};

/// A push on one body: a world-frame force at a body point during [start, start + duration).
struct Push {
  std::string body = "pelvis";
  std::array<double, 3> force{0, 0, 0};  ///< world frame [N]
  std::array<double, 3> point{0, 0, 0};  ///< in the body frame [m]
  double start = 0.5;                    ///< [s]
  double duration = 0.1;                 ///< [s]
};

/// The foot contact law (contact/contact_model.h), AtlasRobot.jl's by default.
struct ContactSettings {
  double stiffness = 500e3;          ///< Hunt–Crossley k [N/m^n]
  double damping = 0.2;              ///< Hunt–Crossley α [s/m]
  double exponent = 1.5;             ///< Hunt–Crossley n [-]
  double mu = 0.8;                   ///< Coulomb friction [-]
  double tangential_stiffness = 20e3;  ///< [N/m]
  double tangential_damping = 100.0;   ///< [N s/m]
  bool operator==(const ContactSettings&) const = default;
  SoftContactModel model() const;
};

struct Scenario {
  std::string urdf;  ///< empty: the Atlas model (scenarios::default_atlas_urdf)
  /// true: the balancing scene (floating base on flat ground, contact at the model's
  /// zero-radius collision spheres, nominal stance); false: the model as its URDF says (a
  /// fixed base stays fixed), no contact, the zero configuration unless q is given.
  bool ground = true;
  /// Initial coordinates (nq) and velocities (nv); empty: the nominal stance on the ground at
  /// rest. Given coordinates are used as they are (not placed on the ground).
  std::vector<double> q, v;
  ControllerSettings controller;
  Push push;
  ContactSettings contact;
  double duration = 2.0;          ///< simulated time [s]
  std::string integrator = "rk4";  ///< sim/integrator.h names: rk4, mk4, dopri5, ros2
  double dt = 0.0;                ///< step [s]; 0: half a controller period
  bool record_trajectory = false;  ///< keep the trajectory (its samples allocate)
  double sample_interval = 0.01;  ///< monitor and trajectory samples [s]
};

/// One scenario's outcome. Every field but wall_time depends only on the scenario, bit for
/// bit, whatever the number of threads or the order the scenarios ran in.
struct ScenarioResult {
  /// simulate's status name (completed, diverged, controller_failure, step_failure), "error"
  /// when the scenario could not be set up (bad model, bad option), "cancelled" when the batch
  /// stopped before it.
  std::string status = "cancelled";
  std::string message;        ///< empty when completed; otherwise one line saying why
  bool standing = false;      ///< completed and the CoM never dropped 0.1 m below its start
  double max_foot_slip = 0;   ///< [m] largest horizontal slide of a foot point that touched
  double com_excursion = 0;   ///< [m] largest distance of the CoM from its start
  double com_height_min = 0;  ///< [m]
  double final_time = 0;      ///< [s] time reached
  long steps = 0;             ///< integrator steps
  double wall_time = 0;       ///< [s] this run's computing time (not deterministic)
  Trajectory<double> trajectory;  ///< with record_trajectory
  bool ok() const { return status == "completed"; }
};

}  // namespace robodyn::batch
