// SoftContact: the contact points of a Mechanism, the environment's half-spaces and the
// contact law, and the function that turns a state (q, v, s) into per-body world wrenches and
// the friction-state rate ṡ (RigidBodyDynamics.jl's contact_dynamics!).
//
// State layout: for contact point i and half-space h the tangential displacement x (3, world
// coordinates, [m]) is s[3 (i·H + h) .. +3), H = number of half-spaces; then the shapes' slots
// (shape_contact.h): per shape and half-space one slot per candidate feature
// (half_space_manifold.h), then per candidate pair of shapes its manifold's slots
// (shape_pairs.h). Points alone give num_states() = 3·P·H, the layout of RBD.jl.
#pragma once

#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "robodyn/contact/collision_shape.h"
#include "robodyn/contact/contact_model.h"
#include "robodyn/contact/half_space.h"
#include "robodyn/contact/shape_contact.h"
#include "robodyn/dynamics/mechanism_state.h"

namespace robodyn {

struct ContactPoint {
  std::string name;
  BodyId body = 0;
  Vec3<double> p_B = Vec3<double>::Zero();  ///< position in the body frame [m]
};

/// The zero-radius collision spheres of a Mechanism (Atlas: 6 per foot) as contact points.
std::vector<ContactPoint> contact_points_from_collisions(const Mechanism& mechanism);

class SoftContact {
 public:
  SoftContact(const Mechanism& mechanism, std::vector<ContactPoint> points,
              std::vector<HalfSpace> half_spaces, const SoftContactModel& model);
  /// With convex shapes too (collision_shape.h): each moving shape against every half-space,
  /// and every pair of shapes on bodies that bodies_may_collide (shape_contact.h). Shapes are
  /// evaluated in double only.
  SoftContact(const Mechanism& mechanism, std::vector<ContactPoint> points, std::vector<ContactShape> shapes,
              std::vector<HalfSpace> half_spaces, const SoftContactModel& model);

  const Mechanism& mechanism() const { return *mechanism_; }
  const std::vector<ContactPoint>& points() const { return points_; }
  const std::vector<HalfSpace>& half_spaces() const { return half_spaces_; }
  const SoftContactModel& model() const { return model_; }
  int num_states() const { return 3 * static_cast<int>(points_.size() * half_spaces_.size()) + shapes_.num_states(); }
  const std::vector<ContactShape>& shapes() const { return shapes_.shapes(); }
  const ShapeContact& shape_contact() const { return shapes_; }
  /// First entry in s of the state of point i against half-space h.
  int state_index(int point, int half_space) const {
    return 3 * (point * static_cast<int>(half_spaces_.size()) + half_space);
  }

  /// wrenches[b] += the world wrench (about the world origin) of every contact force on body
  /// b (size num_bodies); sdot (num_states) ← friction-state rates, zero out of contact.
  /// Returns the number of (point, half-space) pairs in contact. No allocation.
  template <typename T>
  int compute(MechanismState<T>& state, std::span<Force<T>> wrenches,
              std::type_identity_t<Eigen::Ref<VecX<T>>> sdot) const;

  /// Zeroes the friction state of every pair out of contact (RBD.jl resets it when a point
  /// leaves contact); the simulator calls it after each accepted step.
  template <typename T>
  void reset_separated_states(MechanismState<T>& state) const;

 private:
  const Mechanism* mechanism_;
  std::vector<ContactPoint> points_;
  std::vector<HalfSpace> half_spaces_;
  SoftContactModel model_;
  ShapeContact shapes_;
};

#define ROBODYN_DECLARE_SOFT_CONTACT(T)                                                          \
  extern template int SoftContact::compute(MechanismState<T>&, std::span<Force<T>>,              \
                                           std::type_identity_t<Eigen::Ref<VecX<T>>>) const;                         \
  extern template void SoftContact::reset_separated_states(MechanismState<T>&) const;
ROBODYN_DECLARE_SOFT_CONTACT(double)
ROBODYN_DECLARE_SOFT_CONTACT(Dual)
#undef ROBODYN_DECLARE_SOFT_CONTACT

}  // namespace robodyn
