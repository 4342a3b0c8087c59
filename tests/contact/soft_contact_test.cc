// Soft contact forces at hand-set states: the Hunt–Crossley law, the friction cone and the
// friction-state rate, the wrench's point of application, Atlas's 12 foot points, no
// allocation, and bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "allocation_counter.h"
#include "robodyn/contact/contact.h"
#include "robodyn/model/mechanism_builder.h"
#include "robodyn/model/urdf_mechanism.h"
#include "models_dir.h"

namespace robodyn {
namespace {

// A 2 kg body on a floating joint with one contact point at its origin.
Mechanism point_mass() {
  MechanismBuilder b("point");
  const BodyId body = b.add_body("ball", SpatialInertia<double>::from_com(2.0, Vec3<double>::Zero(),
                                                                          Mat3<double>::Identity() * 0.01));
  JointSpec j;
  j.name = "ball_to_world";
  j.type = JointType::floating;
  j.parent = 0;
  j.child = body;
  b.add_joint(j);
  return b.build();
}

// Floating q/v for position p, identity orientation, world velocity `vel` (body frame =
// world axes here).
void set_point(MechanismState<double>& state, const Vec3<double>& p, const Vec3<double>& vel) {
  VecX<double> q(7), v(6);
  q << 1, 0, 0, 0, p.x(), p.y(), p.z();
  v << 0, 0, 0, vel.x(), vel.y(), vel.z();
  state.set_q(q);
  state.set_v(v);
}

struct Fixture {
  Mechanism m = point_mass();
  SoftContactModel model{{.k = 50e3, .alpha = 0.2, .n = 1.5}, {.mu = 0.5, .k = 1e3, .b = 50.0}};
  SoftContact contact{m, {{"p", 1, Vec3<double>::Zero()}}, {HalfSpace::ground()}, model};
  MechanismState<double> state{m};
  std::vector<Force<double>> w = std::vector<Force<double>>(2);
  VecX<double> sdot = VecX<double>::Zero(3);
  Fixture() { state.resize_s(3); }
  int run() {
    for (auto& f : w) f = Force<double>();
    return contact.compute(state, std::span<Force<double>>(w), sdot);
  }
};

TEST(SoftContact, HuntCrossleyNormalForce) {
  Fixture f;
  const double z = 2e-3, zdot = 0.1;  // penetrating at 0.1 m/s
  set_point(f.state, {0.3, -0.2, -z}, {0, 0, -zdot});
  EXPECT_EQ(f.run(), 1);
  const double zn = std::pow(z, 1.5);
  const double expected = 1.5 * 0.2 * 50e3 * zn * zdot + 50e3 * zn;
  // Same formula, different evaluation order: rounding only.
  EXPECT_NEAR(f.w[1].lin.z(), expected, 1e-12 * expected);
  EXPECT_NEAR(f.w[1].lin.x(), 0.0, 1e-15);
  // The wrench is the force at the point p about the world origin: τ = p × f.
  EXPECT_TRUE(f.w[1].ang.isApprox(Vec3<double>(0.3, -0.2, -z).cross(f.w[1].lin), 1e-14));
  EXPECT_TRUE(f.sdot.isZero());  // no tangential motion: the spring does not stretch
}

TEST(SoftContact, NoPullingForceWhenSeparatingFast) {
  Fixture f;
  // Damping term λ zⁿ ż with ż = −10 m/s outweighs k zⁿ (λ·10 = 1.5e5 > k): force clipped to 0.
  set_point(f.state, {0, 0, -1e-3}, {0, 0, 10.0});
  f.run();
  EXPECT_EQ(f.w[1].lin.z(), 0.0);
}

TEST(SoftContact, NoForceAboveTheSurfaceAndStateRateZero) {
  Fixture f;
  set_point(f.state, {0, 0, 1e-3}, {1, 0, -1});
  f.state.mutable_s() << 1e-3, 0, 0;  // a stale friction state is ignored out of contact
  EXPECT_EQ(f.run(), 0);
  EXPECT_TRUE(f.w[1].vector().isZero());
  EXPECT_TRUE(f.sdot.isZero());
  f.contact.reset_separated_states(f.state);
  EXPECT_TRUE(f.state.s().isZero());
}

TEST(SoftContact, FrictionSticksInsideTheConeAndSlidesOnIt) {
  Fixture f;
  const double z = 2e-3;
  const double fn = 50e3 * std::pow(z, 1.5);  // at rest vertically
  // Slow sliding: −k x − b v_t = −50·0.01 = −0.5 N, inside μ f_n ≈ 2.24 N: sticking, ẋ = v_t.
  set_point(f.state, {0, 0, -z}, {0.01, 0, 0});
  f.run();
  EXPECT_NEAR(f.w[1].lin.x(), -0.5, 1e-12);
  EXPECT_NEAR(f.sdot.x(), 0.01, 1e-15);
  // Fast sliding plus a stretched spring: the force lies on the cone, opposite the stick force.
  set_point(f.state, {0, 0, -z}, {1.0, 0.5, 0});
  f.state.mutable_s() << 2e-3, 0, 0;
  f.run();
  const Vec3<double> stick(-1e3 * 2e-3 - 50 * 1.0, -50 * 0.5, 0);
  const Vec3<double> ft(f.w[1].lin.x(), f.w[1].lin.y(), 0);
  EXPECT_NEAR(ft.norm(), 0.5 * fn, 1e-12 * fn);
  EXPECT_TRUE(ft.normalized().isApprox(stick.normalized(), 1e-12));
  EXPECT_TRUE(f.sdot.isApprox((-1e3 * Vec3<double>(2e-3, 0, 0) - ft) / 50.0, 1e-12));
}

TEST(SoftContact, InclinedPlaneNormal) {
  const double theta = 0.3;
  const HalfSpace h = HalfSpace::inclined(theta);
  EXPECT_NEAR(h.normal.norm(), 1.0, 1e-15);
  // The surface z = −x tan θ passes through (1, 0, −tan θ).
  EXPECT_NEAR(h.separation(Vec3<double>(1, 0, -std::tan(theta))), 0.0, 1e-15);
}

TEST(SoftContact, AtlasFootPointsAndNoAllocation) {
  const Mechanism m = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf", {.floating = true});
  const auto points = contact_points_from_collisions(m);
  ASSERT_EQ(points.size(), 12u);
  int left = 0;
  for (const auto& p : points) {
    left += m.body(p.body).name == "l_foot";
    EXPECT_NEAR(p.p_B.z(), -0.07645, 1e-12);  // AtlasRobot.jl's contact height in the foot frame
  }
  EXPECT_EQ(left, 6);
  SoftContact contact(m, points, {HalfSpace::ground()}, atlas_contact_model());
  EXPECT_EQ(contact.num_states(), 36);
  MechanismState<double> state(m);
  state.resize_s(contact.num_states());
  std::vector<Force<double>> w(m.num_bodies());
  VecX<double> sdot(contact.num_states());
  contact.compute(state, std::span<Force<double>>(w), sdot);
  state.mutable_q()[6] = 0.8;  // lower the zero configuration's pelvis until the feet penetrate
  testing::AllocationCounter counter;
  const int n = contact.compute(state, std::span<Force<double>>(w), sdot);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(n, 12);
}

TEST(SoftContact, BadInput) {
  const Mechanism m = point_mass();
  EXPECT_THROW(SoftContact(m, {{"p", 7, Vec3<double>::Zero()}}, {}, {}), Error);
  EXPECT_THROW(SoftContact(m, {}, {HalfSpace{Vec3<double>::Zero(), Vec3<double>::Zero()}}, {}), Error);
  SoftContactModel bad;
  bad.friction.b = 0;
  EXPECT_THROW(SoftContact(m, {}, {}, bad), Error);
}

}  // namespace
}  // namespace robodyn
