// Contact geometry selection and the lowest contact feature (ground_contact.h).
#include "robodyn/sim/ground_contact.h"

#include <algorithm>
#include <limits>

#include "robodyn/common/error.h"
#include "robodyn/contact/half_space_manifold.h"

namespace robodyn {

ContactGeometry contact_geometry_from_name(const std::string& name) {
  if (name == "auto") return ContactGeometry::automatic;
  if (name == "points") return ContactGeometry::points;
  if (name == "shapes") return ContactGeometry::shapes;
  if (name == "all") return ContactGeometry::all;
  throw Error("unknown contact geometry '" + name + "'; expected auto, points, shapes or all");
}

SoftContact contact_from_model(const Mechanism& m, ContactGeometry geometry, std::vector<HalfSpace> half_spaces,
                               const SoftContactModel& model) {
  std::vector<ContactPoint> points = contact_points_from_collisions(m);
  ShapesFromCollisions shapes = contact_shapes_from_collisions(m);
  const bool use_points = geometry != ContactGeometry::shapes;
  const bool use_shapes = geometry == ContactGeometry::shapes || geometry == ContactGeometry::all ||
                          (geometry == ContactGeometry::automatic && points.empty());
  if (!use_points) points.clear();
  if (!use_shapes) shapes.shapes.clear();
  const bool moving_shape = std::any_of(shapes.shapes.begin(), shapes.shapes.end(),
                                        [](const ContactShape& s) { return s.body > 0; });
  if (points.empty() && !moving_shape)
    throw Error("'" + m.name() + "': nothing can touch the ground: no zero-radius collision spheres (contact points)" +
                (use_shapes ? std::string(" and no sphere, box, capsule or cylinder <collision> on a moving body") +
                                  (shapes.skipped_meshes ? " (" + std::to_string(shapes.skipped_meshes) +
                                                               " mesh collisions are not supported yet)"
                                                         : "")
                            : std::string()));
  return SoftContact(m, std::move(points), std::move(shapes.shapes), std::move(half_spaces), model);
}

LowestContact lowest_contact(MechanismState<double>& state, const SoftContact& contact) {
  std::vector<double> heights;
  for (const ContactPoint& c : contact.points()) heights.push_back(state.X_WB(c.body).transform_point(c.p_B).z());
  const HalfSpace ground = HalfSpace::ground();
  ContactCandidate candidates[kMaxHalfSpaceCandidates];
  for (const ContactShape& s : contact.shapes()) {
    if (s.body == 0) continue;
    const Transform<double>& X = state.X_WB(s.body);
    half_space_candidates(s, Transform<double>(X.R * s.X_BG.R, X.transform_point(s.X_BG.p)), ground, candidates);
    for (int k = 0; k < half_space_candidate_count(s.kind); ++k) heights.push_back(-candidates[k].depth);
  }
  LowestContact out;
  if (heights.empty()) return out;
  out.height = *std::min_element(heights.begin(), heights.end());
  out.count = static_cast<int>(std::count_if(heights.begin(), heights.end(),
                                             [&](double h) { return h < out.height + 1e-3; }));
  return out;
}

}  // namespace robodyn
