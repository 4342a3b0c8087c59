// Box–box contact: the separating-axis test on the 15 candidate axes (3 face normals of each
// box, 9 edge cross products; Gottschalk, Lin & Manocha, "OBBTree", SIGGRAPH 1996; Ericson,
// "Real-Time Collision Detection" 2005, §4.4.1) and, for a face axis, a manifold from the
// incident face clipped by the reference face's side planes (Sutherland & Hodgman,
// "Reentrant polygon clipping", CACM 17, 1974).
#pragma once

#include "robodyn/contact/shape_pairs.h"

namespace robodyn {

struct SeparatingAxis {
  double overlap = 0.0;  ///< least overlap of the projections (< 0: apart by at least −overlap) [m]
  Vec3<double> normal = Vec3<double>::UnitZ();  ///< unit axis of least overlap, from b toward a
  int axis = 0;  ///< 0–2: a face of a, 3–5: a face of b, 6–14: edge of a (i) × edge of b (j), 6 + 3i + j
};

/// The axis of least overlap (a face axis unless an edge axis overlaps clearly less, so that
/// resting boxes keep a face manifold).
SeparatingAxis box_box_separating_axis(const ContactShape& a, const Transform<double>& X_WA, const ContactShape& b,
                                       const Transform<double>& X_WB);

/// The contacts of boxes a and b (0 when apart), at most kMaxPairContacts.
int box_box_contacts(const ContactShape& a, const Transform<double>& X_WA, const ContactShape& b,
                     const Transform<double>& X_WB, PairContact* out);

}  // namespace robodyn
