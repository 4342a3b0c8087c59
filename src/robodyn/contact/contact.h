// The contact module's map (docs/design.md#module-habits).
//
// Laws:        HuntCrossleyModel (normal), ViscoelasticCoulombModel (friction),
//              SoftContactModel, atlas_contact_model().
// Geometry:    HalfSpace (ground, inclined), ContactPoint, contact_points_from_collisions;
//              ContactShape (sphere, box, capsule, cylinder), contact_shapes_from_collisions,
//              bodies_may_collide.
// Detection:   half_space_candidates (closed forms), pair_contacts (spheres, capsules, boxes:
//              SAT + clipping), SweepAndPrune; ShapeContact (slots, broad phase, law).
// Evaluation:  SoftContact::compute(state, wrenches, sdot) — per-body world wrenches and the
//              friction-state rate, no allocation; SoftContact::reset_separated_states.
#pragma once

#include "robodyn/contact/collision_shape.h"
#include "robodyn/contact/contact_model.h"
#include "robodyn/contact/half_space.h"
#include "robodyn/contact/soft_contact.h"
#include "robodyn/contact/box_box.h"
#include "robodyn/contact/half_space_manifold.h"
#include "robodyn/contact/shape_pairs.h"
