// Primitive-against-half-space candidates in closed form (half_space_manifold.h).
#include "robodyn/contact/half_space_manifold.h"

namespace robodyn {

int half_space_candidate_count(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::sphere: return 1;
    case ShapeKind::capsule: return 2;
    case ShapeKind::box: return 8;
    case ShapeKind::cylinder: return 8;
  }
  return 0;
}

namespace {

ContactCandidate vertex(const Vec3<double>& p, const HalfSpace& h) { return {p, -h.separation(p)}; }

// A ball of radius r about c: its lowest point and depth r − n·(c − p0).
ContactCandidate ball(const Vec3<double>& c, double r, const HalfSpace& h) {
  return {c - r * h.normal, r - h.separation(c)};
}

// The rim of the disc of centre e, axis u and radius r: the deepest rim point lies along the
// projection w of −n on the disc's plane; three more at quarter turns keep a disc lying flat on
// four supports. When the disc is parallel to the plane (w ≈ 0) every rim point is equally deep
// and the body's x axis serves, below a tilt (1e-6 rad) whose depth differences are negligible.
void rim(const Vec3<double>& e, const Vec3<double>& u, const Vec3<double>& x_axis, double r, const HalfSpace& h,
         ContactCandidate* out) {
  Vec3<double> w = -h.normal + h.normal.dot(u) * u;
  const double norm = w.norm();
  w = norm > 1e-6 ? Vec3<double>(w / norm) : x_axis;
  const Vec3<double> w2 = u.cross(w);
  out[0] = vertex(e + r * w, h);
  out[1] = vertex(e + r * w2, h);
  out[2] = vertex(e - r * w, h);
  out[3] = vertex(e - r * w2, h);
}

}  // namespace

void half_space_candidates(const ContactShape& shape, const Transform<double>& X_WG, const HalfSpace& h,
                           ContactCandidate* out) {
  const Vec3<double>& c = X_WG.p;
  const Vec3<double> axis = X_WG.R.col(2);
  switch (shape.kind) {
    case ShapeKind::sphere: out[0] = ball(c, shape.radius, h); return;
    case ShapeKind::capsule:
      out[0] = ball(c + shape.half_length * axis, shape.radius, h);
      out[1] = ball(c - shape.half_length * axis, shape.radius, h);
      return;
    case ShapeKind::box:
      for (int i = 0; i < 8; ++i) {
        const Vec3<double> corner((i & 1) ? shape.half_extents.x() : -shape.half_extents.x(),
                                  (i & 2) ? shape.half_extents.y() : -shape.half_extents.y(),
                                  (i & 4) ? shape.half_extents.z() : -shape.half_extents.z());
        out[i] = vertex(X_WG.transform_point(corner), h);
      }
      return;
    case ShapeKind::cylinder:
      rim(c + shape.half_length * axis, axis, X_WG.R.col(0), shape.radius, h, out);
      rim(c - shape.half_length * axis, axis, X_WG.R.col(0), shape.radius, h, out + 4);
      return;
  }
}

}  // namespace robodyn
