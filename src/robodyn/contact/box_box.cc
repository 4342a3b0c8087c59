// Box–box separating axes and contact manifold (box_box.h).
#include "robodyn/contact/box_box.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace robodyn {

namespace {

struct Box {
  const Mat3<double>& R;
  const Vec3<double>& c;
  const Vec3<double>& e;
  // Half-width of the box's projection on unit axis L.
  double radius(const Vec3<double>& L) const {
    return e.x() * std::abs(L.dot(R.col(0))) + e.y() * std::abs(L.dot(R.col(1))) + e.z() * std::abs(L.dot(R.col(2)));
  }
};

// Edge axes whose cross product is this short are (nearly) parallel edges: their axis is
// covered by the face axes and its direction would be noise.
constexpr double kParallelEdges = 1e-6;
// An edge axis wins only if it overlaps clearly less than the best face axis, so resting
// boxes whose edges happen to be parallel keep a face manifold (ODE and FCL bias the same way).
constexpr double kFaceBias = 0.95;

// Closest points of segments p + s d, q + t d2 with |s|, |t| ≤ 1 (two box edges).
Vec3<double> edge_midpoint(const Vec3<double>& p, const Vec3<double>& d, const Vec3<double>& q, const Vec3<double>& d2) {
  const Vec3<double> r = p - q;
  const double a = d.squaredNorm(), e = d2.squaredNorm(), b = d.dot(d2), c = d.dot(r), f = d2.dot(r);
  const double denom = a * e - b * b;
  double s = denom > 1e-18 ? std::clamp((b * f - c * e) / denom, -1.0, 1.0) : 0.0;
  const double t = std::clamp((b * s + f) / e, -1.0, 1.0);
  s = std::clamp((b * t - c) / a, -1.0, 1.0);
  return 0.5 * ((p + s * d) + (q + t * d2));
}

// Sutherland–Hodgman: keeps the part of polygon in[0..n) with axis·p ≤ limit; returns its size.
int clip(const Vec3<double>* in, int n, const Vec3<double>& axis, double limit, Vec3<double>* out) {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const Vec3<double>& p = in[i];
    const Vec3<double>& q = in[(i + 1) % n];
    const double dp = axis.dot(p) - limit, dq = axis.dot(q) - limit;
    const bool p_in = dp <= 0, q_in = dq <= 0;
    if (p_in) out[m++] = p;
    if (p_in != q_in) out[m++] = p + (dp / (dp - dq)) * (q - p);
  }
  return m;
}

// Face manifold: the incident box's face most opposed to the reference face normal nf (unit,
// out of the reference box toward the incident one), clipped to the reference face.
int face_contacts(const Box& ref, int k, const Vec3<double>& nf, const Box& inc, const Vec3<double>& normal,
                  PairContact* out) {
  int j = 0;
  (inc.R.transpose() * nf).cwiseAbs().maxCoeff(&j);
  const double s = nf.dot(inc.R.col(j)) > 0 ? -1.0 : 1.0;
  const Vec3<double> ic = inc.c + s * inc.e[j] * inc.R.col(j);
  const Vec3<double> u = inc.e[(j + 1) % 3] * inc.R.col((j + 1) % 3);
  const Vec3<double> v = inc.e[(j + 2) % 3] * inc.R.col((j + 2) % 3);
  std::array<Vec3<double>, 8> poly{ic + u + v, ic - u + v, ic - u - v, ic + u - v}, next;
  int n = 4;
  for (int side = 1; side <= 2 && n > 0; ++side) {
    const int k2 = (k + side) % 3;
    const Vec3<double> axis = ref.R.col(k2);
    const double centre = axis.dot(ref.c);
    n = clip(poly.data(), n, axis, centre + ref.e[k2], next.data());
    n = clip(next.data(), n, -axis, -centre + ref.e[k2], poly.data());
  }
  const double face = nf.dot(ref.c) + ref.e[k];
  int m = 0;
  for (int i = 0; i < n && m < kMaxPairContacts; ++i) {
    const double depth = face - nf.dot(poly[i]);
    if (!(depth > 0)) continue;
    out[m++] = {poly[i] + 0.5 * depth * nf, normal, depth};
  }
  return m;
}

}  // namespace

SeparatingAxis box_box_separating_axis(const ContactShape& a, const Transform<double>& Xa, const ContactShape& b,
                                       const Transform<double>& Xb) {
  const Box A{Xa.R, Xa.p, a.half_extents}, B{Xb.R, Xb.p, b.half_extents};
  const Vec3<double> t = Xa.p - Xb.p;
  SeparatingAxis face{std::numeric_limits<double>::infinity()}, edge{std::numeric_limits<double>::infinity()};
  auto test = [&](Vec3<double> L, int id, SeparatingAxis& best) {
    const double len = L.norm();
    if (len < kParallelEdges) return;
    L /= len;
    const double dist = L.dot(t);
    const double overlap = A.radius(L) + B.radius(L) - std::abs(dist);
    if (overlap < best.overlap) best = {overlap, dist >= 0 ? L : Vec3<double>(-L), id};
  };
  for (int i = 0; i < 3; ++i) test(A.R.col(i), i, face);
  for (int i = 0; i < 3; ++i) test(B.R.col(i), 3 + i, face);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) test(A.R.col(i).cross(B.R.col(j)), 6 + 3 * i + j, edge);
  if (face.overlap < 0 || edge.overlap < 0) return face.overlap <= edge.overlap ? face : edge;
  return edge.overlap < kFaceBias * face.overlap ? edge : face;
}

int box_box_contacts(const ContactShape& a, const Transform<double>& Xa, const ContactShape& b,
                     const Transform<double>& Xb, PairContact* out) {
  const SeparatingAxis sa = box_box_separating_axis(a, Xa, b, Xb);
  if (!(sa.overlap > 0)) return 0;
  const Box A{Xa.R, Xa.p, a.half_extents}, B{Xb.R, Xb.p, b.half_extents};
  if (sa.axis < 3) return face_contacts(A, sa.axis, -sa.normal, B, sa.normal, out);
  if (sa.axis < 6) return face_contacts(B, sa.axis - 3, sa.normal, A, sa.normal, out);
  // Edge–edge: the edge of a nearest b and the edge of b nearest a, along their axes.
  const int i = (sa.axis - 6) / 3, j = (sa.axis - 6) % 3;
  Vec3<double> pa = A.c, pb = B.c;
  for (int k = 0; k < 3; ++k) {
    if (k != i) pa += (A.R.col(k).dot(sa.normal) > 0 ? -1.0 : 1.0) * A.e[k] * A.R.col(k);
    if (k != j) pb += (B.R.col(k).dot(sa.normal) > 0 ? 1.0 : -1.0) * B.e[k] * B.R.col(k);
  }
  out[0] = {edge_midpoint(pa, A.e[i] * A.R.col(i), pb, B.e[j] * B.R.col(j)), sa.normal, sa.overlap};
  return 1;
}

}  // namespace robodyn
