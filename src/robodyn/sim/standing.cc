// Atlas's nominal pose and ground placement (standing.h).
#include "robodyn/sim/standing.h"

#include <cmath>
#include <numbers>

#include "robodyn/common/error.h"
#include "robodyn/dynamics/momentum.h"
#include "robodyn/sim/ground_contact.h"

namespace robodyn {

int set_atlas_nominal_configuration(MechanismState<double>& state) {
  const Mechanism& m = state.mechanism();
  state.set_zero();
  const std::pair<const char*, double> nominal[] = {
      {"l_leg_kny", 1.1},   {"r_leg_kny", 1.1},   {"l_leg_hpy", -0.55},          {"r_leg_hpy", -0.55},
      {"l_leg_aky", -0.55}, {"r_leg_aky", -0.55}, {"l_arm_shx", -1.2},           {"r_arm_shx", 1.2},
      {"l_arm_ely", std::numbers::pi / 2},        {"r_arm_ely", std::numbers::pi / 2},
      {"l_arm_elx", 0.2},   {"r_arm_elx", -0.2}};
  int found = 0;
  VecX<double>& q = state.mutable_q();
  for (const auto& [name, value] : nominal)
    for (const Joint& j : m.joints())
      if (j.name == name && j.nq == 1) {
        q[j.q_index] = value;
        ++found;
      }
  for (const Joint& j : m.joints())
    if (j.type == JointType::floating && j.parent == 0) q[j.q_index + 6] = 0.85;
  return found;
}

Eigen::Matrix3Xd contact_point_positions(MechanismState<double>& state, const SoftContact& contact) {
  Eigen::Matrix3Xd p(3, contact.points().size());
  for (int i = 0; i < static_cast<int>(contact.points().size()); ++i) {
    const ContactPoint& c = contact.points()[i];
    const Transform<double>& X = state.X_WB(c.body);
    p.col(i) = X.R * c.p_B + X.p;
  }
  return p;
}

void place_on_ground(MechanismState<double>& state, const SoftContact& contact) {
  const Mechanism& m = state.mechanism();
  const Joint* base = m.floating_base();
  if (!base)
    throw Error("place_on_ground: '" + m.name() + "' has no floating base (root joint '" +
                (m.num_joints() ? m.joint(0).name : std::string("none")) + "')");
  const LowestContact low = lowest_contact(state, contact);
  if (low.count == 0) throw Error("place_on_ground: no contact points or moving contact shapes");
  const double lowest = low.height;
  const int touching = low.count;
  const auto& law = contact.model().normal;
  const double weight = m.total_mass() * m.gravity().norm();
  const double z = std::pow(weight / (touching * law.k), 1.0 / law.n);
  state.mutable_q()[base->q_index + 6] += -lowest - z;
  state.mutable_v().setZero();
}

StandingMonitor::StandingMonitor(MechanismState<double>& initial, const SoftContact* contact)
    : contact_(contact), com0_(center_of_mass(initial)), com_min_(com0_.z()), com_max_(com0_.z()) {
  if (contact_) {
    p0_ = contact_point_positions(initial, *contact_);
    for (int i = 0; i < p0_.cols(); ++i) tracked_.push_back(p0_(2, i) < 1e-3);
  }
}

void StandingMonitor::update(MechanismState<double>& state) {
  const Vec3<double> com = center_of_mass(state);
  com_min_ = std::min(com_min_, com.z());
  com_max_ = std::max(com_max_, com.z());
  com_dev_ = std::max(com_dev_, (com - com0_).norm());
  if (!contact_) return;
  // Point by point rather than through contact_point_positions: a monitor updated at every
  // sample of a batch run must not allocate.
  const std::vector<ContactPoint>& points = contact_->points();
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (!tracked_[i]) continue;
    const Transform<double>& X = state.X_WB(points[i].body);
    const Vec3<double> p = X.R * points[i].p_B + X.p;
    slip_ = std::max(slip_, (p - p0_.col(i)).head<2>().norm());
  }
}

}  // namespace robodyn
