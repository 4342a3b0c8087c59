// Contact shapes from <collision> geometry and the default collision filter (collision_shape.h).
#include "robodyn/contact/collision_shape.h"

#include <cmath>
#include <variant>

#include "robodyn/common/error.h"

namespace robodyn {

const char* shape_kind_name(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::sphere: return "sphere";
    case ShapeKind::box: return "box";
    case ShapeKind::capsule: return "capsule";
    case ShapeKind::cylinder: return "cylinder";
  }
  return "?";
}

namespace {
void require_dimension(double value, const char* what, const std::string& name) {
  if (!std::isfinite(value) || value < 0)
    throw Error("collision '" + name + "': " + what + " " + std::to_string(value) + " is not a finite non-negative length");
}
}  // namespace

ContactShape ContactShape::sphere(BodyId body, double radius, const Transform<double>& X_BG) {
  ContactShape s;
  s.body = body;
  s.X_BG = X_BG;
  s.kind = ShapeKind::sphere;
  s.radius = radius;
  return s;
}

ContactShape ContactShape::box(BodyId body, const Vec3<double>& size, const Transform<double>& X_BG) {
  ContactShape s;
  s.body = body;
  s.X_BG = X_BG;
  s.kind = ShapeKind::box;
  s.half_extents = 0.5 * size;
  return s;
}

ContactShape ContactShape::capsule(BodyId body, double radius, double length, const Transform<double>& X_BG) {
  ContactShape s = sphere(body, radius, X_BG);
  s.kind = ShapeKind::capsule;
  s.half_length = 0.5 * length;
  return s;
}

ContactShape ContactShape::cylinder(BodyId body, double radius, double length, const Transform<double>& X_BG) {
  ContactShape s = capsule(body, radius, length, X_BG);
  s.kind = ShapeKind::cylinder;
  return s;
}

double ContactShape::bounding_radius() const {
  switch (kind) {
    case ShapeKind::sphere: return radius;
    case ShapeKind::box: return half_extents.norm();
    case ShapeKind::capsule: return radius + half_length;
    case ShapeKind::cylinder: return std::hypot(radius, half_length);
  }
  return 0.0;
}

ShapesFromCollisions contact_shapes_from_collisions(const Mechanism& mechanism) {
  ShapesFromCollisions out;
  for (const Collision& c : mechanism.collisions()) {
    const std::string name = c.name.empty() ? mechanism.body(c.body).name + "_collision_" +
                                                  std::to_string(out.shapes.size())
                                            : c.name;
    ContactShape shape;
    if (const auto* s = std::get_if<SphereGeometry>(&c.geometry)) {
      require_dimension(s->radius, "radius", name);
      if (s->radius == 0.0) continue;  // a contact point (contact_points_from_collisions)
      shape = ContactShape::sphere(c.body, s->radius, c.X_BG);
    } else if (const auto* b = std::get_if<BoxGeometry>(&c.geometry)) {
      for (int i = 0; i < 3; ++i) require_dimension(b->size[i], "box size", name);
      shape = ContactShape::box(c.body, b->size, c.X_BG);
    } else if (const auto* cap = std::get_if<CapsuleGeometry>(&c.geometry)) {
      require_dimension(cap->radius, "radius", name);
      require_dimension(cap->length, "length", name);
      shape = ContactShape::capsule(c.body, cap->radius, cap->length, c.X_BG);
    } else if (const auto* cyl = std::get_if<CylinderGeometry>(&c.geometry)) {
      require_dimension(cyl->radius, "radius", name);
      require_dimension(cyl->length, "length", name);
      shape = ContactShape::cylinder(c.body, cyl->radius, cyl->length, c.X_BG);
    } else {
      ++out.skipped_meshes;
      continue;
    }
    shape.name = name;
    out.shapes.push_back(shape);
  }
  return out;
}

namespace {
// Whether every joint between the body and the world is fixed (it cannot move).
bool fixed_to_world(const Mechanism& m, BodyId b) {
  for (; b > 0; b = m.parent_body(b))
    if (m.joint(b - 1).type != JointType::fixed) return false;
  return true;
}
}  // namespace

bool bodies_may_collide(const Mechanism& mechanism, BodyId a, BodyId b) {
  if (a == b) return false;
  // As MuJoCo's parent filter, the world is exempt: a floating body still lands on the
  // obstacles fixed to the world.
  if ((b > 0 && mechanism.parent_body(a) == b) || (a > 0 && mechanism.parent_body(b) == a)) return false;
  return !(fixed_to_world(mechanism, a) && fixed_to_world(mechanism, b));
}

}  // namespace robodyn
