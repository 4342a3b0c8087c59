// Standing set-ups: AtlasRobot.jl's nominal pose (setnominal!) and placing a robot's contact
// points on the ground at their static penetration.
#pragma once

#include <vector>

#include "robodyn/contact/soft_contact.h"

namespace robodyn {

/// AtlasRobot.jl's setnominal!: zero configuration; knees *_leg_kny 1.1, hip and ankle pitch
/// *_leg_hpy, *_leg_aky −0.55; l_arm_shx −1.2, r_arm_shx 1.2; elbows *_arm_ely π/2,
/// l_arm_elx 0.2, r_arm_elx −0.2; floating base at identity and z = 0.85. Joints the model
/// lacks are skipped; returns how many of the 12 named joints were set.
int set_atlas_nominal_configuration(MechanismState<double>& state);

/// Moves the floating base vertically so the lowest contact point (or shape feature,
/// lowest_contact) sits at the static penetration z with k zⁿ = m g / (features at that height)
/// against the ground z = 0; v = 0. robodyn::Error if the root joint is not floating or
/// nothing can touch.
void place_on_ground(MechanismState<double>& state, const SoftContact& contact);

/// World positions of the contact points (3 × points).
Eigen::Matrix3Xd contact_point_positions(MechanismState<double>& state, const SoftContact& contact);

/// Running figures of a standing (or any) run, updated at samples: centre-of-mass height range
/// and largest distance from its start, and foot slip = largest horizontal displacement of a
/// contact point that started in contact (within 1 mm of the ground or below).
class StandingMonitor {
 public:
  StandingMonitor(MechanismState<double>& initial, const SoftContact* contact);
  void update(MechanismState<double>& state);
  double com_height_min() const { return com_min_; }
  double com_height_max() const { return com_max_; }
  double com_max_deviation() const { return com_dev_; }  ///< [m] from the initial CoM
  double max_foot_slip() const { return slip_; }          ///< [m]

 private:
  const SoftContact* contact_;
  Vec3<double> com0_;
  Eigen::Matrix3Xd p0_;
  std::vector<bool> tracked_;
  double com_min_, com_max_, com_dev_ = 0, slip_ = 0;
};

}  // namespace robodyn
