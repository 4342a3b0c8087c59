// Atlas standing on flat ground in MuJoCo 2.2.2, the same scene as robodyn's standing benchmark:
// the model MujocoPeer loads from the same URDF (exact inertias, no damping, no joint limits),
// plus a small sphere (radius r) at each of robodyn's 12 foot contact points and a ground plane
// at z = −r (so the sphere centres rest where robodyn's points do), and robodyn's own PD hold +
// stance feed-forward applied through qfrc_applied from MuJoCo's control callback (evaluated at
// every dynamics evaluation, i.e. every RK4 stage, as robodyn evaluates its controller).
// MuJoCo's soft contact (solref 0.02 s, critically damped; friction 0.8, pyramidal cone) is
// MuJoCo's own law, not Hunt–Crossley: the scene, points, gains and torques are the same, the
// contact model is each library's.
#pragma once

#include <memory>
#include <string>

#include "robodyn/sim/sim.h"

namespace robodyn::bench {

/// This thread's CPU time [s] (on a shared machine the wall clock also counts other processes).
double thread_cpu_seconds();

enum class MujocoIntegrator { euler, implicit, rk4 };
const char* mujoco_integrator_name(MujocoIntegrator kind);

struct MujocoRun {
  double simulated = 0;      ///< [s]
  double wall = 0;           ///< [s], mj_step calls only
  double cpu = 0;            ///< this thread's CPU time over the same calls [s]
  long steps = 0;
  double com_min = 0, com_max = 0;  ///< CoM height range over the run [m]
  double com_deviation = 0;  ///< largest distance of the CoM from its start [m]
  bool finite = true;        ///< no NaN / MuJoCo warning reset
};

class MujocoStanding {
 public:
  /// `nominal`: robodyn's standing state (nominal pose placed on the ground); `contact`: the
  /// points; `sphere_radius` [m] of MuJoCo's spheres.
  MujocoStanding(const std::string& urdf_path, MechanismState<double>& nominal, const SoftContact& contact,
                 double sphere_radius = 0.005);
  ~MujocoStanding();
  MujocoStanding(const MujocoStanding&) = delete;
  MujocoStanding& operator=(const MujocoStanding&) = delete;

  /// Simulates `duration` seconds from the nominal state under `controller` (robodyn's
  /// PD hold), one thread.
  MujocoRun run(MujocoIntegrator kind, double dt, double duration, Controller<double>& controller);

  int num_contact_geoms() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace robodyn::bench
