// The shapes' narrow and broad phases against independent oracles: primitive-against-plane
// depths against brute-force sampling of the surface; pair contacts against closed forms
// (sphere–sphere, sphere–box outside and inside, stacked boxes, crossed edges); the
// sweep-and-prune pairs against all-pairs tests; equal and opposite pair wrenches; the
// collision filter; no allocation per evaluation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include "allocation_counter.h"
#include "robodyn/contact/contact.h"
#include "robodyn/model/mechanism_builder.h"

namespace robodyn {
namespace {

Transform<double> pose(const Vec3<double>& axis, double angle, const Vec3<double>& p) {
  return Transform<double>(Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(), p);
}

// Deepest point of the shape's surface below the plane by sampling it (the oracle).
double sampled_depth(const ContactShape& s, const Transform<double>& X, const HalfSpace& h) {
  double deepest = -1e9;
  const int n = 400;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = static_cast<double>(i) / n, phi = 2 * std::numbers::pi * j / n;
      Vec3<double> p;
      if (s.kind == ShapeKind::cylinder)  // the rims (the deepest point of a cylinder is on one)
        p = Vec3<double>(s.radius * std::cos(phi), s.radius * std::sin(phi), (i % 2 ? 1 : -1) * s.half_length);
      else if (s.kind == ShapeKind::capsule) {
        const double theta = std::numbers::pi * u;
        p = s.radius * Vec3<double>(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
        p.z() += p.z() > 0 ? s.half_length : -s.half_length;
      } else {
        const double theta = std::numbers::pi * u;
        p = s.radius * Vec3<double>(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      }
      deepest = std::max(deepest, -h.separation(X.transform_point(p)));
    }
  return deepest;
}

TEST(HalfSpaceCandidates, DeepestFeatureMatchesSampledSurface) {
  const HalfSpace plane = HalfSpace::inclined(0.3);
  const std::vector<ContactShape> shapes{ContactShape::sphere(1, 0.1), ContactShape::capsule(1, 0.05, 0.4),
                                         ContactShape::cylinder(1, 0.08, 0.3)};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const ContactShape& s : shapes)
    for (int trial = 0; trial < 20; ++trial) {
      const Transform<double> X = pose({u(rng), u(rng), u(rng)}, 3 * u(rng), {u(rng), u(rng), 0.05 * u(rng)});
      ContactCandidate c[kMaxHalfSpaceCandidates];
      half_space_candidates(s, X, plane, c);
      double deepest = -1e9;
      for (int k = 0; k < half_space_candidate_count(s.kind); ++k) {
        deepest = std::max(deepest, c[k].depth);
        EXPECT_NEAR(-plane.separation(c[k].p), c[k].depth, 1e-12) << "the point is at its depth";
      }
      // Sampling at 400 steps misses the extreme by ≤ r (1 − cos(π/400)) ≈ 3e-6 r.
      EXPECT_NEAR(deepest, sampled_depth(s, X, plane), 5e-6) << shape_kind_name(s.kind) << " trial " << trial;
    }
}

TEST(HalfSpaceCandidates, BoxCornersAndFlatManifolds) {
  ContactCandidate c[kMaxHalfSpaceCandidates];
  const ContactShape box = ContactShape::box(1, {0.2, 0.4, 0.1});
  half_space_candidates(box, Transform<double>(Mat3<double>::Identity(), {0, 0, 0.049}), HalfSpace::ground(), c);
  int below = 0;
  for (int k = 0; k < 8; ++k)
    if (c[k].depth > 0) {
      ++below;
      EXPECT_NEAR(c[k].depth, 1e-3, 1e-15);
      EXPECT_NEAR(std::abs(c[k].p.x()), 0.1, 1e-15);
      EXPECT_NEAR(std::abs(c[k].p.y()), 0.2, 1e-15);
    }
  EXPECT_EQ(below, 4);
  // A cylinder on its end: 4 rim points at depth 1 mm, at radius r about the axis.
  const ContactShape cyl = ContactShape::cylinder(1, 0.08, 0.3);
  half_space_candidates(cyl, Transform<double>(Mat3<double>::Identity(), {1, 2, 0.149}), HalfSpace::ground(), c);
  below = 0;
  for (int k = 0; k < 8; ++k)
    if (c[k].depth > 0) {
      ++below;
      EXPECT_NEAR(c[k].depth, 1e-3, 1e-12);
      EXPECT_NEAR((c[k].p - Vec3<double>(1, 2, c[k].p.z())).norm(), 0.08, 1e-12);
    }
  EXPECT_EQ(below, 4);
  // A capsule lying: both end spheres.
  const ContactShape cap = ContactShape::capsule(1, 0.05, 0.4);
  half_space_candidates(cap, pose(Vec3<double>::UnitY(), std::numbers::pi / 2, {0, 0, 0.049}), HalfSpace::ground(), c);
  EXPECT_NEAR(c[0].depth, 1e-3, 1e-12);
  EXPECT_NEAR(c[1].depth, 1e-3, 1e-12);
  EXPECT_NEAR(std::abs(c[0].p.x() - c[1].p.x()), 0.4, 1e-12);
}

TEST(PairContacts, SpheresAndSphereBoxClosedForms) {
  PairContact out[kMaxPairContacts];
  const ContactShape a = ContactShape::sphere(1, 0.1), b = ContactShape::sphere(2, 0.2);
  const Vec3<double> dir = Vec3<double>(1, 2, -2) / 3.0;
  ASSERT_EQ(pair_contacts(a, Transform<double>(Mat3<double>::Identity(), 0.29 * dir), b, Transform<double>(), out), 1);
  EXPECT_NEAR(out[0].depth, 0.01, 1e-14);
  EXPECT_NEAR((out[0].normal - dir).norm(), 0, 1e-14);
  EXPECT_NEAR((out[0].p - 0.195 * dir).norm(), 0, 1e-14);  // midway between the surfaces
  EXPECT_EQ(pair_contacts(a, Transform<double>(Mat3<double>::Identity(), 0.31 * dir), b, Transform<double>(), out), 0);
  EXPECT_NEAR(pair_signed_distance(a, Transform<double>(Mat3<double>::Identity(), 0.31 * dir), b, Transform<double>()),
              0.01, 1e-14);
  // Sphere near a rotated box's corner region: distance to the nearest point of the box.
  const ContactShape box = ContactShape::box(2, {0.2, 0.4, 0.6});
  const Transform<double> Xb = pose({0, 0, 1}, 0.4, {1, 0, 0});
  const Vec3<double> corner_local(0.1, 0.2, 0.3), offset_local = Vec3<double>(1, 1, 1).normalized() * 0.08;
  const Vec3<double> centre = Xb.transform_point(corner_local + offset_local);
  ASSERT_EQ(pair_contacts(a, Transform<double>(Mat3<double>::Identity(), centre), box, Xb, out), 1);
  EXPECT_NEAR(out[0].depth, 0.02, 1e-14);
  EXPECT_NEAR((out[0].normal - Xb.R * offset_local.normalized()).norm(), 0, 1e-12);
  // Box first: the normal flips (from the sphere toward the box).
  ASSERT_EQ(pair_contacts(box, Xb, a, Transform<double>(Mat3<double>::Identity(), centre), out), 1);
  EXPECT_NEAR((out[0].normal + Xb.R * offset_local.normalized()).norm(), 0, 1e-12);
  // Centre inside, 0.03 below the +y face: depth r + 0.03 through that face.
  const Vec3<double> inside = Xb.transform_point({0.0, 0.17, 0.0});
  ASSERT_EQ(pair_contacts(a, Transform<double>(Mat3<double>::Identity(), inside), box, Xb, out), 1);
  EXPECT_NEAR(out[0].depth, 0.13, 1e-14);
  EXPECT_NEAR((out[0].normal - Xb.R.col(1)).norm(), 0, 1e-14);
}

TEST(PairContacts, StackedBoxesGiveTheFourCornersOfTheSmallerFace) {
  PairContact out[kMaxPairContacts];
  const ContactShape top = ContactShape::box(2, {0.2, 0.2, 0.1}), bottom = ContactShape::box(1, {0.4, 0.5, 0.2});
  const Transform<double> Xt = pose({0, 0, 1}, 0.3, {0.05, -0.02, 0.1 + 0.05 - 2e-4});
  for (int order = 0; order < 2; ++order) {
    const int n = order == 0 ? pair_contacts(top, Xt, bottom, Transform<double>(), out)
                             : pair_contacts(bottom, Transform<double>(), top, Xt, out);
    ASSERT_EQ(n, 4) << "order " << order;
    for (int k = 0; k < n; ++k) {
      EXPECT_NEAR(out[k].depth, 2e-4, 1e-12);
      EXPECT_NEAR(out[k].normal.z(), order == 0 ? 1.0 : -1.0, 1e-12);
      EXPECT_NEAR(out[k].p.z(), 0.1 - 1e-4, 1e-12);  // midway in the overlap
      const Vec3<double> local = Xt.R.transpose() * (out[k].p - Xt.p);
      EXPECT_NEAR(std::abs(local.x()), 0.1, 1e-12);
      EXPECT_NEAR(std::abs(local.y()), 0.1, 1e-12);
    }
  }
}

TEST(PairContacts, CrossedEdgesGiveOnePointAtTheirOverlap) {
  PairContact out[kMaxPairContacts];
  const ContactShape a = ContactShape::box(1, {1, 1, 1}), b = ContactShape::box(2, {1, 1, 1});
  const double s = std::sqrt(0.5), overlap = 0.01;
  // a: edge along x pointing down; b: edge along y pointing up, the edges crossing at x = y = 0.
  const Transform<double> Xa = pose({1, 0, 0}, std::numbers::pi / 4, {0, 0, 2 * s - overlap});
  const Transform<double> Xb = pose({0, 1, 0}, std::numbers::pi / 4, {0, 0, 0});
  ASSERT_EQ(pair_contacts(a, Xa, b, Xb, out), 1);
  EXPECT_NEAR(out[0].depth, overlap, 1e-12);
  EXPECT_NEAR(out[0].normal.z(), 1.0, 1e-12);
  EXPECT_NEAR((out[0].p - Vec3<double>(0, 0, s - overlap / 2)).norm(), 0, 1e-12);
  EXPECT_NEAR(box_box_separating_axis(a, pose({1, 0, 0}, std::numbers::pi / 4, {0, 0, 2 * s + 0.02}), b, Xb).overlap,
              -0.02, 1e-12);
}

TEST(SweepAndPrune, ReportsExactlyTheOverlappingPairs) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  const int n = 60;
  std::vector<Aabb> boxes(n);
  SweepAndPrune sap;
  sap.reset(n);
  for (int frame = 0; frame < 5; ++frame) {
    for (Aabb& b : boxes) {
      const Vec3<double> c(u(rng), u(rng), u(rng)), half = Vec3<double>(u(rng), u(rng), u(rng)) * 0.15;
      b = {c - half, c + half};
    }
    std::set<std::pair<int, int>> expected, found;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (boxes[i].overlaps(boxes[j])) expected.insert({i, j});
    sap.overlapping_pairs(boxes, [&](int i, int j) { EXPECT_TRUE(found.insert({i, j}).second); });
    EXPECT_EQ(found, expected);
    EXPECT_GT(expected.size(), 10u);
  }
}

// Three floating boxes in a stack plus a sphere on a child link of the top one.
Mechanism stack() {
  MechanismBuilder b("stack");
  for (int i = 0; i < 3; ++i) {
    const BodyId body = b.add_body("box" + std::to_string(i), SpatialInertia<double>::from_com(
                                                                   1.0, Vec3<double>::Zero(), Mat3<double>::Identity() * 0.01));
    JointSpec j;
    j.name = "joint" + std::to_string(i);
    j.type = JointType::floating;
    j.child = body;
    j.X_PJ.p = Vec3<double>(0.01 * i, 0, 0.05 + 0.1 * i - 2e-4 * (i + 1));
    b.add_joint(j);
    b.add_collision({"box" + std::to_string(i), body, Transform<double>(), BoxGeometry{{0.2, 0.2, 0.1}}, ""});
  }
  const BodyId arm = b.add_body("arm", SpatialInertia<double>::from_com(0.1, Vec3<double>::Zero(), Mat3<double>::Identity() * 1e-3));
  JointSpec j;
  j.name = "arm_joint";
  j.type = JointType::revolute;
  j.parent = 3;
  j.child = arm;
  j.axis = Vec3<double>::UnitZ();
  b.add_joint(j);
  b.add_collision({"ball", arm, Transform<double>(), SphereGeometry{0.04}, ""});
  return b.build();
}

TEST(ShapeContact, FilterPairsWrenchesAndNoAllocation) {
  const Mechanism m = stack();
  EXPECT_FALSE(bodies_may_collide(m, 3, 4));  // parent and child
  EXPECT_TRUE(bodies_may_collide(m, 1, 0));   // the world is exempt
  const ShapesFromCollisions shapes = contact_shapes_from_collisions(m);
  ASSERT_EQ(shapes.shapes.size(), 4u);
  SoftContact contact(m, {}, shapes.shapes, {HalfSpace::ground()}, atlas_contact_model());
  // 3 box pairs and the ball against boxes 0 and 1, not against its parent box 2.
  EXPECT_EQ(contact.shape_contact().pairs().size(), 5u);
  MechanismState<double> state(m);
  state.set_zero();
  state.resize_s(contact.num_states());
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1e-5, 1e-5);
  for (int i = 0; i < state.s().size(); ++i) state.mutable_s()[i] = u(rng);  // friction springs stretched
  for (int i = 0; i < state.v().size(); ++i) state.mutable_v()[i] = 100 * u(rng);
  std::vector<Force<double>> w(m.num_bodies());
  VecX<double> sdot(contact.num_states());
  auto run = [&] {
    for (auto& f : w) f = Force<double>();
    return contact.compute(state, std::span<Force<double>>(w), sdot);
  };
  EXPECT_EQ(run(), 4 + 4 + 4);  // box 0 on the ground, boxes 1 on 0 and 2 on 1
  // Without the ground's wrench on box 0, the pair wrenches cancel.
  SoftContact pairs_only(m, {}, shapes.shapes, {}, atlas_contact_model());
  state.resize_s(pairs_only.num_states());
  for (auto& f : w) f = Force<double>();
  VecX<double> sdot2(pairs_only.num_states());
  EXPECT_EQ(pairs_only.compute(state, std::span<Force<double>>(w), sdot2), 8);
  Force<double> total;
  for (const auto& f : w) total += f;
  EXPECT_LT(total.lin.norm() + total.ang.norm(), 1e-9 * (w[2].lin.norm() + 1));
  EXPECT_GT(w[1].lin.norm(), 1.0);  // box 0 carries the pair force of box 1 (≈ 4 × 1.4 N)
  state.resize_s(contact.num_states());
  run();
  testing::AllocationCounter counter;
  run();
  contact.reset_separated_states(state);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace robodyn
