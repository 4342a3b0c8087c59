// ShapeContact (shape_contact.h): slots, the broad phase and the per-point law for the shapes.
#include "robodyn/contact/shape_contact.h"

#include <cmath>

#include "robodyn/common/error.h"
#include "robodyn/contact/contact_law.h"
#include "robodyn/contact/half_space_manifold.h"
#include "robodyn/contact/shape_pairs.h"

namespace robodyn {

namespace {

// The world box of a shape at pose X, exact for each kind.
Aabb world_box(const ContactShape& s, const Transform<double>& X) {
  Vec3<double> half = Vec3<double>::Zero();
  const Vec3<double> axis = X.R.col(2);
  switch (s.kind) {
    case ShapeKind::sphere: half.setConstant(s.radius); break;
    case ShapeKind::box: half = X.R.cwiseAbs() * s.half_extents; break;
    case ShapeKind::capsule: half = s.half_length * axis.cwiseAbs() + Vec3<double>::Constant(s.radius); break;
    case ShapeKind::cylinder:
      for (int i = 0; i < 3; ++i)
        half[i] = s.half_length * std::abs(axis[i]) + s.radius * std::sqrt(std::max(0.0, 1.0 - axis[i] * axis[i]));
      break;
  }
  return {X.p - half, X.p + half};
}

Vec3<double> point_velocity(MechanismState<double>& state, BodyId body, const Vec3<double>& p) {
  const Motion<double>& V = state.world_twists()[body];
  return V.lin + V.ang.cross(p);
}

}  // namespace

ShapeContact::ShapeContact(const Mechanism& mechanism, std::vector<ContactShape> shapes,
                           const std::vector<HalfSpace>& half_spaces, const SoftContactModel& model, int state_offset)
    : shapes_(std::move(shapes)), half_spaces_(half_spaces), model_(model) {
  const int n = static_cast<int>(shapes_.size());
  int next = state_offset;
  for (const ContactShape& s : shapes_) {
    if (s.body < 0 || s.body >= mechanism.num_bodies())
      throw Error("contact shape '" + s.name + "': body id " + std::to_string(s.body) + " is not a body of '" +
                  mechanism.name() + "'");
    if (s.body == 0) {
      half_space_state_.push_back(-1);
      continue;
    }
    half_space_state_.push_back(next);
    next += 3 * half_space_candidate_count(s.kind) * static_cast<int>(half_spaces_.size());
  }
  pair_of_.assign(static_cast<std::size_t>(n) * n, -1);
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const int slots = pair_slot_count(shapes_[a].kind, shapes_[b].kind);
      if (slots == 0 || !bodies_may_collide(mechanism, shapes_[a].body, shapes_[b].body)) continue;
      pair_of_[a * n + b] = static_cast<int>(pairs_.size());
      pairs_.push_back({a, b, next, slots});
      next += 3 * slots;
    }
  num_states_ = next - state_offset;
  X_WG_.resize(n);
  boxes_.resize(n);
  sweep_.reset(n);
  touched_.assign(pairs_.size(), 0);
}

int ShapeContact::half_space_state_index(int shape, int half_space) const {
  const int first = half_space_state_[shape];
  return first < 0 ? -1 : first + 3 * half_space_candidate_count(shapes_[shape].kind) * half_space;
}

void ShapeContact::update_poses(MechanismState<double>& state) const {
  const auto& X_WB = state.world_transforms();
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    const Transform<double>& X = X_WB[shapes_[i].body];
    X_WG_[i] = Transform<double>(X.R * shapes_[i].X_BG.R, X.R * shapes_[i].X_BG.p + X.p);
  }
}

template <typename OnPair>
void ShapeContact::for_each_overlapping_pair(OnPair&& on_pair) const {
  if (pairs_.empty()) return;
  const int n = static_cast<int>(shapes_.size());
  for (int i = 0; i < n; ++i) boxes_[i] = world_box(shapes_[i], X_WG_[i]);
  sweep_.overlapping_pairs(boxes_, [&](int a, int b) {
    const int pair = pair_of_[a * n + b];
    if (pair >= 0) on_pair(pairs_[pair], pair);
  });
}

int ShapeContact::compute(MechanismState<double>& state, std::span<Force<double>> wrenches,
                          Eigen::Ref<VecX<double>> sdot) const {
  if (shapes_.empty()) return 0;
  update_poses(state);
  const VecX<double>& s = state.s();
  int in_contact = 0;
  ContactCandidate candidates[kMaxHalfSpaceCandidates];
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    const ContactShape& shape = shapes_[i];
    if (shape.body == 0) continue;
    const int count = half_space_candidate_count(shape.kind);
    for (std::size_t h = 0; h < half_spaces_.size(); ++h) {
      const int first = half_space_state_index(static_cast<int>(i), static_cast<int>(h));
      half_space_candidates(shape, X_WG_[i], half_spaces_[h], candidates);
      for (int k = 0; k < count; ++k) {
        double* xdot = sdot.data() + first + 3 * k;
        if (!(candidates[k].depth > 0)) {
          xdot[0] = xdot[1] = xdot[2] = 0.0;
          continue;
        }
        ++in_contact;
        const Vec3<double>& p = candidates[k].p;
        const Vec3<double> f = soft_contact_force(model_, half_spaces_[h].normal, candidates[k].depth,
                                                  point_velocity(state, shape.body, p), s.data() + first + 3 * k, xdot);
        wrenches[shape.body] += Force<double>::at_point(p, f);
      }
    }
  }
  if (pairs_.empty()) return in_contact;
  for (const Pair& pair : pairs_) sdot.segment(pair.state, 3 * pair.slots).setZero();
  PairContact contacts[kMaxPairContacts];
  for_each_overlapping_pair([&](const Pair& pair, int) {
    const ContactShape& a = shapes_[pair.a];
    const ContactShape& b = shapes_[pair.b];
    const int n = pair_contacts(a, X_WG_[pair.a], b, X_WG_[pair.b], contacts);
    for (int k = 0; k < n && k < pair.slots; ++k) {
      const Vec3<double>& p = contacts[k].p;
      const Vec3<double> v_rel = point_velocity(state, a.body, p) - point_velocity(state, b.body, p);
      const Vec3<double> f = soft_contact_force(model_, contacts[k].normal, contacts[k].depth, v_rel,
                                                s.data() + pair.state + 3 * k, sdot.data() + pair.state + 3 * k);
      if (a.body > 0) wrenches[a.body] += Force<double>::at_point(p, f);
      if (b.body > 0) wrenches[b.body] += Force<double>::at_point(p, Vec3<double>(-f));
      ++in_contact;
    }
  });
  return in_contact;
}

void ShapeContact::reset_separated_states(MechanismState<double>& state) const {
  if (shapes_.empty()) return;
  update_poses(state);
  VecX<double>& s = state.mutable_s();
  ContactCandidate candidates[kMaxHalfSpaceCandidates];
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    if (shapes_[i].body == 0) continue;
    for (std::size_t h = 0; h < half_spaces_.size(); ++h) {
      const int first = half_space_state_index(static_cast<int>(i), static_cast<int>(h));
      half_space_candidates(shapes_[i], X_WG_[i], half_spaces_[h], candidates);
      for (int k = 0; k < half_space_candidate_count(shapes_[i].kind); ++k)
        if (!(candidates[k].depth > 0)) s.segment<3>(first + 3 * k).setZero();
    }
  }
  if (pairs_.empty()) return;
  std::fill(touched_.begin(), touched_.end(), 0);
  PairContact contacts[kMaxPairContacts];
  for_each_overlapping_pair([&](const Pair& pair, int index) {
    const int n = pair_contacts(shapes_[pair.a], X_WG_[pair.a], shapes_[pair.b], X_WG_[pair.b], contacts);
    touched_[index] = 1;
    if (n < pair.slots) s.segment(pair.state + 3 * n, 3 * (pair.slots - n)).setZero();
  });
  for (std::size_t i = 0; i < pairs_.size(); ++i)
    if (!touched_[i]) s.segment(pairs_[i].state, 3 * pairs_[i].slots).setZero();
}

}  // namespace robodyn
