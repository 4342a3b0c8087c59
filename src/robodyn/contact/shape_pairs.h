// Narrow phase between two convex primitives on different bodies, in closed form:
//   sphere–sphere, capsule–sphere, capsule–capsule: closest points of the cores (a point or a
//     segment) against the sum of the radii (Ericson 2005, §5.1.9 for segment–segment);
//   sphere–box: the sphere centre clamped to the box (Ericson 2005, §5.1.3), or, centre inside,
//     the nearest face;
//   box–box: the separating-axis test on the 15 axes (Gottschalk, Lin & Manocha, OBBTree,
//     SIGGRAPH 1996) giving the normal of least overlap; on a face axis the incident face is
//     clipped against the reference face's side planes (Sutherland–Hodgman) for a manifold of up
//     to 8 points, so stacked boxes rest on their 4 corners; on an edge–edge axis one point
//     midway between the two edges (as Smith's dBoxBox in ODE).
// Pairs with a cylinder, and capsule–box, are not supported yet (pair_slot_count 0).
#pragma once

#include "robodyn/contact/collision_shape.h"

namespace robodyn {

/// One contact point between shapes a and b: the point (world, midway between the two
/// surfaces), the unit normal from b toward a (the force on a is along +normal) and the
/// penetration depth (> 0) [m].
struct PairContact {
  Vec3<double> p = Vec3<double>::Zero();
  Vec3<double> normal = Vec3<double>::UnitZ();
  double depth = 0.0;
};

inline constexpr int kMaxPairContacts = 8;

/// Friction slots of a pair of these kinds: 8 for box–box, 1 for the other supported pairs,
/// 0 when the pair is not supported.
int pair_slot_count(ShapeKind a, ShapeKind b);

/// out[0 .. n) ← the contacts of a at X_WA with b at X_WB (world poses of the shapes' frames);
/// returns n (0: apart or unsupported). For box–box the order of the points follows the clipped
/// incident face, so a resting manifold keeps its slots.
int pair_contacts(const ContactShape& a, const Transform<double>& X_WA, const ContactShape& b,
                  const Transform<double>& X_WB, PairContact* out);

/// Signed distance between the two shapes' surfaces as the narrow phase sees it: minus the
/// deepest penetration when they overlap, else the closest distance for the closed forms of
/// spheres and capsules, and the separating-axis gap (a lower bound) for pairs with a box.
double pair_signed_distance(const ContactShape& a, const Transform<double>& X_WA, const ContactShape& b,
                            const Transform<double>& X_WB);

}  // namespace robodyn
