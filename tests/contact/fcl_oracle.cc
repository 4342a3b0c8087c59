// The pair narrow phase against FCL (the Flexible Collision Library, Debian libfcl-dev) on
// random poses: the signed distance of sphere–sphere, sphere–box, capsule–capsule and
// capsule–sphere pairs (FCL's distance when apart, its penetration depth when overlapping —
// for capsules, whose FCL depth is unreliable, r_a + r_b minus a searched core distance),
// and for box–box the penetration depth and normal of overlapping pairs and, apart, that the
// separating-axis gap is a lower bound of FCL's distance.
#include <gtest/gtest.h>

#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "robodyn/contact/contact.h"

namespace robodyn {
namespace {

std::shared_ptr<fcl::CollisionGeometryd> fcl_shape(const ContactShape& s) {
  switch (s.kind) {
    case ShapeKind::sphere: return std::make_shared<fcl::Sphered>(s.radius);
    case ShapeKind::box: return std::make_shared<fcl::Boxd>(2.0 * s.half_extents);
    case ShapeKind::capsule: return std::make_shared<fcl::Capsuled>(s.radius, 2.0 * s.half_length);
    case ShapeKind::cylinder: return std::make_shared<fcl::Cylinderd>(s.radius, 2.0 * s.half_length);
  }
  return nullptr;
}

fcl::CollisionObjectd fcl_object(const ContactShape& s, const Transform<double>& X) {
  fcl::Transform3d T = fcl::Transform3d::Identity();
  T.linear() = X.R;
  T.translation() = X.p;
  return fcl::CollisionObjectd(fcl_shape(s), T);
}

struct FclAnswer {
  bool overlap = false;
  double distance = 0;  ///< apart: the distance; overlapping: the penetration depth
  Vec3<double> normal = Vec3<double>::Zero();  ///< overlapping: from a toward b (FCL's convention)
};

FclAnswer ask_fcl(const ContactShape& a, const Transform<double>& Xa, const ContactShape& b,
                  const Transform<double>& Xb) {
  fcl::CollisionObjectd oa = fcl_object(a, Xa), ob = fcl_object(b, Xb);
  fcl::CollisionRequestd request(1, true);
  fcl::CollisionResultd result;
  FclAnswer out;
  if (fcl::collide(&oa, &ob, request, result) > 0) {
    out.overlap = true;
    out.distance = result.getContact(0).penetration_depth;
    out.normal = result.getContact(0).normal;
    return out;
  }
  fcl::DistanceRequestd drequest(true);
  fcl::DistanceResultd dresult;
  out.distance = fcl::distance(&oa, &ob, drequest, dresult);
  return out;
}

// Distance between the cores (segments) of two capsules by ternary search over the first
// segment of the distance to the second (convex along the segment): an oracle for overlapping
// capsules, whose FCL penetration depth (GJK/EPA on curved supports) is centimetres off.
double core_distance(const ContactShape& a, const Transform<double>& Xa, const ContactShape& b,
                     const Transform<double>& Xb) {
  const Vec3<double> b0 = Xb.transform_point({0, 0, -b.half_length}), b1 = Xb.transform_point({0, 0, b.half_length});
  auto to_b = [&](double s) {
    const Vec3<double> p = Xa.transform_point({0, 0, s * a.half_length});
    const Vec3<double> d = b1 - b0;
    const double t = d.squaredNorm() > 0 ? std::clamp((p - b0).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    return (p - (b0 + t * d)).norm();
  };
  double lo = -1, hi = 1;
  for (int i = 0; i < 200; ++i) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (to_b(m1) < to_b(m2))
      hi = m2;
    else
      lo = m1;
  }
  return to_b(0.5 * (lo + hi));
}

Transform<double> random_pose(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-1, 1);
  const Vec3<double> axis(u(rng), u(rng), u(rng));
  return Transform<double>(Eigen::AngleAxisd(3.2 * u(rng), axis.normalized()).toRotationMatrix(),
                           spread * Vec3<double>(u(rng), u(rng), u(rng)));
}

struct Counts {
  int overlapping = 0, apart = 0, same_depth = 0;
};

Counts check_pairs(const ContactShape& a, const ContactShape& b, int trials, double spread) {
  std::mt19937 rng(11);
  Counts counts;
  for (int t = 0; t < trials; ++t) {
    const Transform<double> Xa = random_pose(rng, spread), Xb = random_pose(rng, spread);
    FclAnswer fcl = ask_fcl(a, Xa, b, Xb);
    const bool round = a.kind != ShapeKind::box && b.kind != ShapeKind::box;
    if (round && a.kind == ShapeKind::capsule) {
      const double depth = a.radius + b.radius - core_distance(a, Xa, b, Xb);
      if (depth > 0) fcl = {true, depth, fcl.overlap ? fcl.normal : Vec3<double>::Zero()};
    }
    const double ours = pair_signed_distance(a, Xa, b, Xb);
    const std::string what = std::string(shape_kind_name(a.kind)) + "-" + shape_kind_name(b.kind) + " trial " +
                             std::to_string(t);
    if (fcl.overlap) {
      ++counts.overlapping;
      const bool boxes = a.kind == ShapeKind::box && b.kind == ShapeKind::box;
      const bool same = std::abs(-ours - fcl.distance) <= 1e-6 + 1e-4 * fcl.distance;
      counts.same_depth += same;
      // Box–box: both prefer a face axis to an edge axis of slightly less overlap (ours by
      // 5 %, FCL's by its own fudge factor), so near ties may pick different axes.
      if (boxes)
        EXPECT_NEAR(-ours, fcl.distance, 1e-6 + 0.06 * fcl.distance) << what;
      else
        EXPECT_TRUE(same) << what << ": ours " << -ours << ", FCL " << fcl.distance;
      PairContact contacts[kMaxPairContacts];
      const int n = pair_contacts(a, Xa, b, Xb, contacts);
      EXPECT_GT(n, 0) << what;
      // Ours points from b toward a; the normal is defined only where the depth is not tied.
      if (n > 0 && same && fcl.distance > 1e-3 && !round) {
        EXPECT_GT(-contacts[0].normal.dot(fcl.normal), 0.999) << what;
      }
    } else {
      ++counts.apart;
      if (a.kind == ShapeKind::box && b.kind == ShapeKind::box)
        EXPECT_LE(ours, fcl.distance + 1e-9) << what;  // the SAT gap is a lower bound
      else
        EXPECT_NEAR(ours, fcl.distance, 1e-6) << what;
    }
  }
  return counts;
}

TEST(PairsAgainstFcl, RandomPairs) {
  const ContactShape sphere = ContactShape::sphere(1, 0.15), sphere2 = ContactShape::sphere(2, 0.1);
  const ContactShape box = ContactShape::box(1, {0.3, 0.2, 0.4}), box2 = ContactShape::box(2, {0.25, 0.35, 0.15});
  const ContactShape capsule = ContactShape::capsule(1, 0.08, 0.3), capsule2 = ContactShape::capsule(2, 0.05, 0.2);
  const std::pair<const ContactShape*, const ContactShape*> pairs[] = {
      {&sphere, &sphere2}, {&sphere, &box2}, {&box, &sphere2}, {&capsule, &capsule2}, {&capsule, &sphere2},
      {&box, &box2}};
  for (const auto& [a, b] : pairs) {
    const Counts c = check_pairs(*a, *b, 400, 0.25);
    // Both sides of the question asked often enough to mean something.
    EXPECT_GT(c.overlapping, 40) << shape_kind_name(a->kind) << "-" << shape_kind_name(b->kind);
    EXPECT_GT(c.apart, 40) << shape_kind_name(a->kind) << "-" << shape_kind_name(b->kind);
    EXPECT_GE(c.same_depth, 0.9 * c.overlapping) << shape_kind_name(a->kind) << "-" << shape_kind_name(b->kind);
  }
}

}  // namespace
}  // namespace robodyn
