// The contact module's map (docs/design.md#module-habits).
//
// Laws:        HuntCrossleyModel (normal), ViscoelasticCoulombModel (friction),
//              SoftContactModel, atlas_contact_model().
// Geometry:    HalfSpace (ground, inclined), ContactPoint, contact_points_from_collisions.
// Evaluation:  SoftContact::compute(state, wrenches, sdot) — per-body world wrenches and the
//              friction-state rate, no allocation; SoftContact::reset_separated_states.
#pragma once

#include "robodyn/contact/contact_model.h"
#include "robodyn/contact/half_space.h"
#include "robodyn/contact/soft_contact.h"
