// SoftContact construction, contact points from collision spheres, and the explicit
// instantiations of the contact computation for double and Dual.
#include "robodyn/contact/soft_contact_impl.h"

#include <cmath>
#include <variant>

#include "robodyn/common/error.h"

namespace robodyn {

std::vector<ContactPoint> contact_points_from_collisions(const Mechanism& mechanism) {
  std::vector<ContactPoint> points;
  for (const Collision& c : mechanism.collisions()) {
    const auto* sphere = std::get_if<SphereGeometry>(&c.geometry);
    if (sphere == nullptr || sphere->radius != 0.0) continue;
    const std::string name = c.name.empty() ? mechanism.body(c.body).name + "_" + c.group + "_" +
                                                  std::to_string(points.size())
                                            : c.name;
    points.push_back({name, c.body, c.X_BG.p});
  }
  return points;
}

SoftContact::SoftContact(const Mechanism& mechanism, std::vector<ContactPoint> points,
                         std::vector<HalfSpace> half_spaces, const SoftContactModel& model)
    : SoftContact(mechanism, std::move(points), {}, std::move(half_spaces), model) {}

SoftContact::SoftContact(const Mechanism& mechanism, std::vector<ContactPoint> points, std::vector<ContactShape> shapes,
                         std::vector<HalfSpace> half_spaces, const SoftContactModel& model)
    : mechanism_(&mechanism), points_(std::move(points)), half_spaces_(std::move(half_spaces)), model_(model) {
  for (const ContactPoint& p : points_)
    if (p.body <= 0 || p.body >= mechanism.num_bodies())
      throw Error("contact point '" + p.name + "': body id " + std::to_string(p.body) +
                  " is not a moving body of '" + mechanism.name() + "' (expected 1.." +
                  std::to_string(mechanism.num_bodies() - 1) + ")");
  for (HalfSpace& h : half_spaces_) {
    const double n = h.normal.norm();
    if (!(n > 1e-9) || !h.point.allFinite())
      throw Error("half-space: normal must be a finite non-zero vector (got norm " + std::to_string(n) + ")");
    h.normal /= n;
  }
  if (!(model_.normal.k > 0 && model_.normal.alpha >= 0 && model_.normal.n > 0 && model_.friction.mu >= 0 &&
        model_.friction.k >= 0 && model_.friction.b > 0))
    throw Error("soft contact model: expected k > 0, alpha >= 0, n > 0, mu >= 0, friction k >= 0, b > 0");
  if (!shapes.empty())
    shapes_ = ShapeContact(mechanism, std::move(shapes), half_spaces_, model_,
                           3 * static_cast<int>(points_.size() * half_spaces_.size()));
}

#define ROBODYN_INSTANTIATE_SOFT_CONTACT(T)                                                       \
  template int SoftContact::compute(MechanismState<T>&, std::span<Force<T>>, std::type_identity_t<Eigen::Ref<VecX<T>>>) const; \
  template void SoftContact::reset_separated_states(MechanismState<T>&) const;
ROBODYN_INSTANTIATE_SOFT_CONTACT(double)
ROBODYN_INSTANTIATE_SOFT_CONTACT(Dual)

}  // namespace robodyn
