// Narrow phase of a convex primitive against a half-space, in closed form: a fixed list of
// candidate features per shape, each with its deepest point and its penetration depth. The
// list is fixed so that feature i keeps friction state i while it stays in contact.
//   sphere   1: the lowest point c − r n
//   capsule  2: the lowest points of the two end spheres (a capsule lying down rests on both)
//   box      8: the corners (those below the plane form the manifold: 4 for a box on a face)
//   cylinder 8: per end disc, its deepest rim point and the rim points at 90°, 180°, 270° from
//            it (a cylinder on its end rests on 4 rim points, lying down on 2)
// References: Ericson, "Real-Time Collision Detection" (2005), §5.2.2–5.2.3 (primitive
// against plane); Coumans' and Todorov's plane manifolds (Bullet, MuJoCo) for the idea of a
// few deepest features instead of one point.
#pragma once

#include "robodyn/contact/collision_shape.h"
#include "robodyn/contact/half_space.h"

namespace robodyn {

/// A contact candidate: the feature's deepest point (world, on the shape's surface) and its
/// penetration depth along the contact normal (> 0: in contact) [m].
struct ContactCandidate {
  Vec3<double> p = Vec3<double>::Zero();
  double depth = 0.0;
};

inline constexpr int kMaxHalfSpaceCandidates = 8;

/// How many candidates a shape of this kind has against a half-space (its friction slots).
int half_space_candidate_count(ShapeKind kind);

/// out[0 .. half_space_candidate_count) ← the candidates of `shape` at world pose X_WG.
void half_space_candidates(const ContactShape& shape, const Transform<double>& X_WG, const HalfSpace& half_space,
                           ContactCandidate* out);

}  // namespace robodyn
