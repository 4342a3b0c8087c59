// The soft contact a model gets on flat ground (`robodyn simulate --ground`): its zero-radius
// collision spheres as contact points and/or its convex collision shapes, and the placement of
// a floating-base robot at rest on the ground.
#pragma once

#include <string>

#include "robodyn/contact/soft_contact.h"

namespace robodyn {

enum class ContactGeometry {
  automatic,  ///< the contact points if the model declares any (RBD.jl's convention), else the shapes
  points,     ///< the zero-radius spheres only
  shapes,     ///< the convex shapes only
  all         ///< both
};
/// "auto", "points", "shapes", "all"; robodyn::Error naming the choices otherwise.
ContactGeometry contact_geometry_from_name(const std::string& name);

/// SoftContact against `half_spaces` with the chosen geometry of `mechanism`. robodyn::Error
/// (naming the model) when that leaves nothing that can touch.
SoftContact contact_from_model(const Mechanism& mechanism, ContactGeometry geometry, std::vector<HalfSpace> half_spaces,
                               const SoftContactModel& model);

/// The lowest world height of the contact's points and of its moving shapes' candidate
/// features at `state`, and how many lie within 1 mm of it.
struct LowestContact {
  double height = 0.0;
  int count = 0;
};
LowestContact lowest_contact(MechanismState<double>& state, const SoftContact& contact);

}  // namespace robodyn
