// Closed-form pair contacts for spheres, capsules and sphere–box, and the dispatch over shape
// kinds (shape_pairs.h); box–box is in box_box.cc.
#include "robodyn/contact/shape_pairs.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "robodyn/contact/box_box.h"

namespace robodyn {

namespace {

// Two balls (cores a, b with radii ra, rb): contact when |a − b| < ra + rb. The direction
// falls back to +z for coincident centres (any direction is as good, none is right).
int balls(const Vec3<double>& a, double ra, const Vec3<double>& b, double rb, PairContact* out) {
  const Vec3<double> d = a - b;
  const double dist = d.norm();
  const double depth = ra + rb - dist;
  if (!(depth > 0)) return 0;
  out->normal = dist > 1e-12 ? Vec3<double>(d / dist) : Vec3<double>::UnitZ();
  out->depth = depth;
  out->p = b + (rb - 0.5 * depth) * out->normal;
  return 1;
}

// Closest points of segments p1 + s d1, p2 + t d2 with s, t ∈ [0, 1] (Ericson 2005, §5.1.9).
std::pair<Vec3<double>, Vec3<double>> closest_on_segments(const Vec3<double>& p1, const Vec3<double>& d1,
                                                          const Vec3<double>& p2, const Vec3<double>& d2) {
  const Vec3<double> r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a <= 1e-18 && e <= 1e-18) return {p1, p2};
  if (a <= 1e-18) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-18) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-18 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return {p1 + s * d1, p2 + t * d2};
}

// The core of a sphere (a point) or capsule (a segment): its start and direction in the world.
std::pair<Vec3<double>, Vec3<double>> core(const ContactShape& s, const Transform<double>& X) {
  if (s.kind == ShapeKind::sphere) return {X.p, Vec3<double>::Zero()};
  const Vec3<double> half = s.half_length * X.R.col(2);
  return {X.p - half, 2.0 * half};
}

int cores(const ContactShape& a, const Transform<double>& Xa, const ContactShape& b, const Transform<double>& Xb,
          PairContact* out) {
  const auto [pa, da] = core(a, Xa);
  const auto [pb, db] = core(b, Xb);
  const auto [ca, cb] = closest_on_segments(pa, da, pb, db);
  return balls(ca, a.radius, cb, b.radius, out);
}

// Sphere a against box b, from the sphere centre in the box frame.
int sphere_box(const ContactShape& a, const Transform<double>& Xa, const ContactShape& b, const Transform<double>& Xb,
               PairContact* out) {
  const Vec3<double> c = Xb.R.transpose() * (Xa.p - Xb.p);
  const Vec3<double>& e = b.half_extents;
  const Vec3<double> q = c.cwiseMax(-e).cwiseMin(e);
  const Vec3<double> d = c - q;
  const double dist = d.norm();
  if (dist > 1e-12) {  // centre outside the box: the clamped point is the closest
    const double depth = a.radius - dist;
    if (!(depth > 0)) return 0;
    out->normal = Xb.R * (d / dist);
    out->depth = depth;
    out->p = Xb.transform_point(q) - 0.5 * depth * out->normal;  // midway to the sphere's deepest point
    return 1;
  }
  // Centre inside: push out through the nearest face.
  const Vec3<double> gap = e - c.cwiseAbs();
  int i = 0;
  gap.minCoeff(&i);
  const double sign = c[i] >= 0 ? 1.0 : -1.0;
  out->normal = sign * Xb.R.col(i);
  out->depth = a.radius + gap[i];
  Vec3<double> face = c;
  face[i] = sign * e[i];
  out->p = Xb.transform_point(face) - 0.5 * out->depth * out->normal;
  return 1;
}

bool is_round(ShapeKind k) { return k == ShapeKind::sphere || k == ShapeKind::capsule; }

}  // namespace

int pair_slot_count(ShapeKind a, ShapeKind b) {
  if (a == ShapeKind::box && b == ShapeKind::box) return kMaxPairContacts;
  if (is_round(a) && is_round(b)) return 1;
  if ((a == ShapeKind::sphere && b == ShapeKind::box) || (a == ShapeKind::box && b == ShapeKind::sphere)) return 1;
  return 0;
}

int pair_contacts(const ContactShape& a, const Transform<double>& Xa, const ContactShape& b,
                  const Transform<double>& Xb, PairContact* out) {
  if (is_round(a.kind) && is_round(b.kind)) return cores(a, Xa, b, Xb, out);
  if (a.kind == ShapeKind::sphere && b.kind == ShapeKind::box) return sphere_box(a, Xa, b, Xb, out);
  if (a.kind == ShapeKind::box && b.kind == ShapeKind::sphere) {
    const int n = sphere_box(b, Xb, a, Xa, out);
    if (n) out->normal = -out->normal;
    return n;
  }
  if (a.kind == ShapeKind::box && b.kind == ShapeKind::box) return box_box_contacts(a, Xa, b, Xb, out);
  return 0;
}

double pair_signed_distance(const ContactShape& a, const Transform<double>& Xa, const ContactShape& b,
                            const Transform<double>& Xb) {
  if (a.kind == ShapeKind::box && b.kind == ShapeKind::box) return -box_box_separating_axis(a, Xa, b, Xb).overlap;
  if (is_round(a.kind) && is_round(b.kind)) {
    const auto [pa, da] = core(a, Xa);
    const auto [pb, db] = core(b, Xb);
    const auto [ca, cb] = closest_on_segments(pa, da, pb, db);
    return (ca - cb).norm() - a.radius - b.radius;
  }
  const bool sphere_first = a.kind == ShapeKind::sphere;
  const ContactShape& s = sphere_first ? a : b;
  const ContactShape& box = sphere_first ? b : a;
  const Transform<double>& Xs = sphere_first ? Xa : Xb;
  const Transform<double>& Xbox = sphere_first ? Xb : Xa;
  const Vec3<double> c = Xbox.R.transpose() * (Xs.p - Xbox.p);
  const Vec3<double> q = c.cwiseMax(-box.half_extents).cwiseMin(box.half_extents);
  if ((c - q).norm() > 1e-12) return (c - q).norm() - s.radius;
  return -(s.radius + (box.half_extents - c.cwiseAbs()).minCoeff());
}

}  // namespace robodyn
