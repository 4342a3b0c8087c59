// Collision shapes in simulation, against closed forms:
//  - at rest, a box (4 corners), a sphere, a capsule lying down (2 end spheres), a cylinder on
//    its end (4 rim points) and two stacked boxes sit at their height minus the Hunt–Crossley
//    static penetration z with N k zⁿ = (weight carried) for N supports — a wrong support count
//    moves the height by a factor N^(1/n) of z, far outside the tolerance;
//  - a box on an incline sticks for tan θ < μ and slides at g (sin θ − μ cos θ) for tan θ > μ;
//  - an elastic-limit ball impact (no gravity) leaves with the restitution 1 − α v₀ that the
//    Hunt–Crossley damping λ = 1.5 α k predicts (Hunt & Crossley 1975; Marhefka & Orin 1999),
//    so it loses ½ m v₀² (1 − e²); with α = 0 nothing is lost.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "robodyn/model/mechanism_builder.h"
#include "robodyn/sim/sim.h"

namespace robodyn {
namespace {

constexpr double g = 9.81;

struct Object {
  std::string name;
  double mass;
  Geometry geometry;
  Vec3<double> position;
  Mat3<double> R = Mat3<double>::Identity();  // orientation of the body (and its shape)
};

// A scene: each object on its own floating joint from the world, its collision shape at the
// body origin, a diagonal inertia of a 10 cm ball (the rest tests do not depend on it).
Mechanism scene(const std::vector<Object>& objects, const Vec3<double>& gravity = {0, 0, -g}) {
  MechanismBuilder b("scene");
  b.set_gravity(gravity);
  for (const Object& o : objects) {
    const BodyId body = b.add_body(o.name, SpatialInertia<double>::from_com(o.mass, Vec3<double>::Zero(),
                                                                            Mat3<double>::Identity() * 0.004 * o.mass));
    JointSpec j;
    j.name = o.name + "_joint";
    j.type = JointType::floating;
    j.child = body;
    j.X_PJ = Transform<double>(o.R, o.position);
    b.add_joint(j);
    Collision c;
    c.name = o.name;
    c.body = body;
    c.geometry = o.geometry;
    b.add_collision(c);
  }
  return b.build();
}

SimulationOptions<double> rk4(const SoftContact& contact, double dt) {
  SimulationOptions<double> options;
  options.integrator = IntegratorKind::rk4;
  options.integrator_options.dt = dt;
  options.contact = &contact;
  options.record = false;
  return options;
}

// Static penetration of n_supports equal supports carrying `weight` [N].
double penetration(const SoftContactModel& model, double weight, int n_supports) {
  return std::pow(weight / (n_supports * model.normal.k), 1.0 / model.normal.n);
}

TEST(ShapeContactSimulation, ShapesRestAtTheirAnalyticHeights) {
  const double hz = 0.05, r = 0.1, rc = 0.05, hc = 0.15, rcyl = 0.08, hcyl = 0.1;
  const Mat3<double> lying = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3<double>::UnitY()).toRotationMatrix();
  // α = 1 damps the settling (rate 0.75 α g ≈ 7 /s for any mass and support count) so the
  // ~1 mm drop into contact has died out to ~1e-8 m after 1.5 s.
  SoftContactModel model = atlas_contact_model();
  model.normal.alpha = 1.0;
  struct Expect {
    double height;
    int supports;
  };
  const std::vector<Object> objects{
      {"box", 1.0, BoxGeometry{{0.2, 0.3, 2 * hz}}, {0, 0, hz}},
      {"sphere", 2.0, SphereGeometry{r}, {1, 0, r}},
      {"capsule", 1.5, CapsuleGeometry{rc, 2 * hc}, {2, 0, rc}, lying},
      {"cylinder", 3.0, CylinderGeometry{rcyl, 2 * hcyl}, {3, 0, hcyl}}};
  const std::vector<Expect> expect{{hz, 4}, {r, 1}, {rc, 2}, {hcyl, 4}};
  const Mechanism m = scene(objects);
  const SoftContact contact = contact_from_model(m, ContactGeometry::automatic, {HalfSpace::ground()}, model);
  ASSERT_EQ(contact.shapes().size(), 4u);
  MechanismState<double> state(m);
  state.set_zero();
  const auto result = simulate<double>(state, 1.5, nullptr, rk4(contact, 5e-4));
  ASSERT_TRUE(result.ok()) << result.message;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const double z = penetration(model, objects[i].mass * g, expect[i].supports);
    const double wrong = penetration(model, objects[i].mass * g, expect[i].supports == 1 ? 2 : expect[i].supports / 2);
    ASSERT_GT(std::abs(wrong - z), 5e-5);  // the tolerance below separates the right support count
    EXPECT_NEAR(state.X_WB(i + 1).p.z(), expect[i].height - z, 2e-6) << objects[i].name << ", z = " << z;
    EXPECT_NEAR(state.X_WB(i + 1).p.x(), objects[i].position.x(), 1e-6) << objects[i].name;
    const Motion<double>& V = state.world_twists()[i + 1];
    EXPECT_LT((V.lin + V.ang.cross(state.X_WB(i + 1).p)).norm(), 1e-4) << objects[i].name;
  }
}

TEST(ShapeContactSimulation, StackedBoxesRestAtTheirAnalyticHeights) {
  const double h1 = 0.05, h2 = 0.04, m1 = 2.0, m2 = 1.0;
  SoftContactModel model = atlas_contact_model();
  model.normal.alpha = 1.0;
  const Mechanism m = scene({{"bottom", m1, BoxGeometry{{0.3, 0.3, 2 * h1}}, {0, 0, h1}},
                             {"top", m2, BoxGeometry{{0.2, 0.2, 2 * h2}}, {0.01, 0.02, 2 * h1 + h2}}});
  const SoftContact contact = contact_from_model(m, ContactGeometry::automatic, {HalfSpace::ground()}, model);
  ASSERT_EQ(contact.shape_contact().pairs().size(), 1u);
  MechanismState<double> state(m);
  state.set_zero();
  const auto result = simulate<double>(state, 1.5, nullptr, rk4(contact, 5e-4));
  ASSERT_TRUE(result.ok()) << result.message;
  const double z1 = penetration(model, (m1 + m2) * g, 4), z2 = penetration(model, m2 * g, 4);
  EXPECT_NEAR(state.X_WB(1).p.z(), h1 - z1, 2e-6);
  EXPECT_NEAR(state.X_WB(2).p.z(), 2 * h1 - z1 - z2 + h2, 3e-6);
  EXPECT_NEAR(state.X_WB(2).p.x(), 0.01, 1e-6);
  EXPECT_LT(state.v().norm(), 1e-3);
}

// A 0.2 × 0.2 × 0.1 m box (1 kg) aligned with a plane tilted by θ; its velocity down the slope
// after `duration` and the distance it went.
std::pair<double, double> box_on_incline(double theta, double mu, double duration) {
  const double h = 0.05;
  SoftContactModel model = atlas_contact_model();
  model.friction.mu = mu;
  const HalfSpace plane = HalfSpace::inclined(theta);
  const double z = penetration(model, g * std::cos(theta), 4);
  const Mat3<double> R = Eigen::AngleAxisd(theta, Vec3<double>::UnitY()).toRotationMatrix();
  const Mechanism m = scene({{"box", 1.0, BoxGeometry{{0.2, 0.2, 2 * h}}, plane.normal * (h - z), R}});
  const SoftContact contact = contact_from_model(m, ContactGeometry::automatic, {plane}, model);
  MechanismState<double> state(m);
  state.set_zero();
  const Vec3<double> start = state.X_WB(1).p;
  const auto result = simulate<double>(state, duration, nullptr, rk4(contact, 2e-4));
  EXPECT_TRUE(result.ok()) << result.message;
  const Vec3<double> downhill(std::cos(theta), 0, -std::sin(theta));
  const Motion<double>& V = state.world_twists()[1];
  return {downhill.dot(V.lin + V.ang.cross(state.X_WB(1).p)), downhill.dot(state.X_WB(1).p - start)};
}

TEST(ShapeContactSimulation, BoxSticksOnAnInclineBelowTanThetaEqualsMu) {
  const double mu = 0.8, theta = std::atan(mu) - 0.05;
  const auto [speed1, distance1] = box_on_incline(theta, mu, 1.0);
  const auto [speed2, distance2] = box_on_incline(theta, mu, 2.0);
  // The stiction springs hold: the box settles within a fraction of a millimetre (the springs'
  // deflection m g sin θ / (4 k_f) ≈ 0.07 mm, the first swing and the tilt onto the lower
  // edge), then stops: no creep between 1 s and 2 s. Sliding would have gone ~0.3 m.
  EXPECT_LT(std::abs(distance2), 1e-3);
  EXPECT_LT(std::abs(distance2 - distance1), 1e-6);
  EXPECT_LT(std::abs(speed2), 1e-5);
}

TEST(ShapeContactSimulation, BoxSlidesOnAnInclineAboveTanThetaEqualsMu) {
  const double mu = 0.8, theta = std::atan(mu) + 0.1;
  const auto [speed, distance] = box_on_incline(theta, mu, 1.0);
  const double a = g * (std::sin(theta) - mu * std::cos(theta));  // Coulomb sliding
  EXPECT_NEAR(speed, a * 1.0, 0.02 * a);
  EXPECT_NEAR(distance, 0.5 * a, 0.03 * a);
}

// Outgoing / incoming speed of a 1 kg, 5 cm ball thrown at v0 onto the ground without gravity.
double restitution(double v0, double alpha) {
  SoftContactModel model = atlas_contact_model();
  model.normal.alpha = alpha;
  const Mechanism m = scene({{"ball", 1.0, SphereGeometry{0.05}, {0, 0, 0.05 + 1e-4}}}, Vec3<double>::Zero());
  const SoftContact contact = contact_from_model(m, ContactGeometry::automatic, {HalfSpace::ground()}, model);
  MechanismState<double> state(m);
  state.set_zero();
  state.mutable_v()[5] = -v0;  // body-frame linear velocity = world (identity orientation)
  const auto result = simulate<double>(state, 0.1, nullptr, rk4(contact, 2e-5));
  EXPECT_TRUE(result.ok()) << result.message;
  EXPECT_GT(state.X_WB(1).p.z(), 0.05) << "still in contact";
  return state.v()[5] / v0;
}

TEST(ShapeContactSimulation, BallImpactLosesWhatHuntCrossleyDampingPredicts) {
  const double alpha = 0.2;
  EXPECT_NEAR(restitution(0.05, 0.0), 1.0, 1e-6);  // no damping, no loss
  for (double v0 : {0.05, 0.1}) {
    const double e = restitution(v0, alpha), predicted = 1.0 - alpha * v0;
    // First order in α v₀ (≤ 0.02): the next term is O((α v₀)²) ≤ 4e-4.
    EXPECT_NEAR(e, predicted, 0.1 * alpha * v0) << "v0 " << v0;
    const double lost = 0.5 * v0 * v0 * (1 - e * e), expected = 0.5 * v0 * v0 * (1 - predicted * predicted);
    EXPECT_NEAR(lost, expected, 0.1 * expected) << "v0 " << v0;
  }
}

}  // namespace
}  // namespace robodyn
