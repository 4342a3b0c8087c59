// Convex primitives for contact, taken from a Mechanism's <collision> geometry, and the default
// collision filter. Zero-radius spheres are not shapes: they stay contact points
// (soft_contact.h), the path Atlas's foot points take.
#pragma once

#include <string>
#include <vector>

#include "robodyn/model/mechanism.h"

namespace robodyn {

enum class ShapeKind { sphere, box, capsule, cylinder };
const char* shape_kind_name(ShapeKind kind);

/// A convex primitive fixed to a body. Its own frame G has the primitive's axis (capsule,
/// cylinder) along z and its centre at the origin.
struct ContactShape {
  std::string name;
  BodyId body = 0;  ///< 0: fixed to the world (an obstacle)
  Transform<double> X_BG;
  ShapeKind kind = ShapeKind::sphere;
  double radius = 0.0;                                    ///< sphere, capsule, cylinder [m]
  double half_length = 0.0;                               ///< capsule (without caps), cylinder [m]
  Vec3<double> half_extents = Vec3<double>::Zero();       ///< box [m]

  static ContactShape sphere(BodyId body, double radius, const Transform<double>& X_BG = {});
  static ContactShape box(BodyId body, const Vec3<double>& size, const Transform<double>& X_BG = {});
  static ContactShape capsule(BodyId body, double radius, double length, const Transform<double>& X_BG = {});
  static ContactShape cylinder(BodyId body, double radius, double length, const Transform<double>& X_BG = {});

  /// Radius of the smallest ball about the shape's centre that holds it [m] (for AABBs).
  double bounding_radius() const;
};

struct ShapesFromCollisions {
  std::vector<ContactShape> shapes;
  int skipped_meshes = 0;  ///< <mesh> collisions (convex hulls are not supported yet)
};

/// Every sphere (radius > 0), box, capsule and cylinder <collision> of the mechanism's bodies;
/// meshes are counted and skipped. robodyn::Error for a negative or non-finite dimension.
ShapesFromCollisions contact_shapes_from_collisions(const Mechanism& mechanism);

/// The default filter (as MuJoCo's parent–child exclusion): two bodies may touch unless they are
/// the same body, one is the other's parent (other than the world), or both are fixed to the
/// world.
bool bodies_may_collide(const Mechanism& mechanism, BodyId a, BodyId b);

}  // namespace robodyn
