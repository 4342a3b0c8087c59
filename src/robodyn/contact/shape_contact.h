// ShapeContact: the convex shapes of a Mechanism in soft contact with the half-spaces and with
// each other — the part of SoftContact (soft_contact.h) beyond zero-radius points.
//  - Shape against half-space: the fixed candidate features of half_space_manifold.h; feature i
//    owns friction slot i, so a corner keeps its stiction spring while it stays down.
//  - Shape against shape: a sweep-and-prune broad phase (sweep_and_prune.h) over world AABBs,
//    then the closed forms of shape_pairs.h for the candidate pairs, fixed at construction: the
//    shapes on bodies that bodies_may_collide, of kinds pair_slot_count supports. Each pair
//    owns pair_slot_count slots, manifold point i using slot i; the force on a is equal and
//    opposite to the one on b, both at the contact point.
// Each contact point gets the law of contact_law.h with the shared SoftContactModel.
// The broad phase keeps its sort order between calls, so one ShapeContact must not be
// evaluated by two threads at once (give each its own SoftContact). Double only.
#pragma once

#include <span>
#include <vector>

#include "robodyn/contact/collision_shape.h"
#include "robodyn/contact/contact_model.h"
#include "robodyn/contact/half_space.h"
#include "robodyn/contact/sweep_and_prune.h"
#include "robodyn/dynamics/mechanism_state.h"

namespace robodyn {

class ShapeContact {
 public:
  struct Pair {
    int a = 0, b = 0;  ///< shape indices, a < b
    int state = 0;     ///< first friction-state entry in s
    int slots = 0;     ///< friction slots (manifold points)
  };

  ShapeContact() = default;
  /// `state_offset`: where the shapes' friction states start in s.
  ShapeContact(const Mechanism& mechanism, std::vector<ContactShape> shapes, const std::vector<HalfSpace>& half_spaces,
               const SoftContactModel& model, int state_offset);

  const std::vector<ContactShape>& shapes() const { return shapes_; }
  const std::vector<Pair>& pairs() const { return pairs_; }
  int num_states() const { return num_states_; }
  /// First state entry of shape i's slots against half-space h (−1 for a shape fixed to the world).
  int half_space_state_index(int shape, int half_space) const;

  /// As SoftContact::compute for the shapes: adds the contact wrenches, sets the rates of the
  /// shapes' states (zero out of contact); returns the contact points in contact. No allocation.
  int compute(MechanismState<double>& state, std::span<Force<double>> wrenches, Eigen::Ref<VecX<double>> sdot) const;
  /// Zeroes the states of the slots out of contact.
  void reset_separated_states(MechanismState<double>& state) const;

 private:
  void update_poses(MechanismState<double>& state) const;
  template <typename OnPair>
  void for_each_overlapping_pair(OnPair&& on_pair) const;

  std::vector<ContactShape> shapes_;
  std::vector<HalfSpace> half_spaces_;
  SoftContactModel model_;
  std::vector<int> half_space_state_;  ///< per shape, first entry (−1: world-fixed)
  std::vector<Pair> pairs_;
  std::vector<int> pair_of_;           ///< shapes² table: pair index or −1
  int num_states_ = 0;
  // Per-evaluation workspace (sized at construction).
  mutable std::vector<Transform<double>> X_WG_;
  mutable std::vector<Aabb> boxes_;
  mutable SweepAndPrune sweep_;
  mutable std::vector<char> touched_;
};

}  // namespace robodyn
