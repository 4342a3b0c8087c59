// Soft contact in simulation: a dropped ball bounces and comes to rest at the penetration
// where k zⁿ = m g, and a box on an inclined plane sticks at μ = tan θ + 0.01 and slides at
// μ = tan θ − 0.01 (RigidBodyDynamics.jl's test_simulate.jl oracles).
#include <gtest/gtest.h>

#include <cmath>

#include "robodyn/model/mechanism_builder.h"
#include "robodyn/sim/sim.h"

namespace robodyn {
namespace {

Mechanism floating_body(const std::string& name, double mass, const Mat3<double>& I_com) {
  MechanismBuilder b(name);
  const BodyId body = b.add_body(name, SpatialInertia<double>::from_com(mass, Vec3<double>::Zero(), I_com));
  JointSpec j;
  j.name = name + "_to_world";
  j.type = JointType::floating;
  j.child = body;
  b.add_joint(j);
  return b.build();
}

TEST(ContactSimulation, DroppedBallBouncesAndRestsAtTheStaticPenetration) {
  const double m = 1.0, k = 50e3;
  const Mechanism ball = floating_body("ball", m, Mat3<double>::Identity() * 4e-3);
  // α = 1 (as in RBD.jl's tests) so the bounces die out within the simulated 3 s.
  SoftContactModel model{{.k = k, .alpha = 1.0, .n = 1.5}, {.mu = 0.5, .k = 1e3, .b = 50.0}};
  SoftContact contact(ball, {{"center", 1, Vec3<double>::Zero()}}, {HalfSpace::ground()}, model);
  MechanismState<double> state(ball);
  state.mutable_q() << 1, 0, 0, 0, 0, 0, 0.5;
  SimulationOptions<double> options;
  options.contact = &contact;
  options.integrator_options.dt = 1e-4;
  options.sample_interval = 1e-3;
  const auto result = simulate<double>(state, 3.0, nullptr, options);
  ASSERT_TRUE(result.ok()) << result.message;
  int takeoffs = 0;  // contact → flight transitions
  for (int i = 1; i < result.trajectory.size(); ++i)
    takeoffs += result.trajectory.q[i - 1][6] <= 0.0 && result.trajectory.q[i][6] > 0.0;
  EXPECT_GE(takeoffs, 2);
  const double z_static = std::pow(m * 9.81 / k, 1.0 / 1.5);  // k zⁿ = m g
  // In-contact oscillation decays at λ z^1.5/(2m) ≈ 7 /s: after ≥ 2 s of contact, e^-14
  // leaves ~1e-6 z of the initial ~mm amplitude; 1e-8 m is a relative 3e-6 of z_static.
  EXPECT_NEAR(-state.q()[6], z_static, 1e-8);
  EXPECT_LT(state.v().norm(), 1e-4);
}

struct InclineRun {
  double early_x, late_x, final_x;
};

// A 0.2 × 0.2 × 0.1 m box on its four bottom corners, aligned with a plane tilted by θ,
// released at rest; positions along the slope at 1 s, 1.5 s and the end (2 s).
InclineRun box_on_incline(double theta, double mu) {
  const double a = 0.1, h = 0.05, mass = 1.0;
  const Mat3<double> I = Vec3<double>(mass * (0.04 + 0.01) / 12, mass * (0.04 + 0.01) / 12, mass * 0.08 / 12).asDiagonal();
  const Mechanism box = floating_body("box", mass, I);
  std::vector<ContactPoint> corners;
  for (double x : {-a, a})
    for (double y : {-a, a}) corners.push_back({"corner", 1, Vec3<double>(x, y, -h)});
  SoftContactModel model{{.k = 50e3, .alpha = 1.0, .n = 1.5}, {.mu = mu, .k = 20e3, .b = 100.0}};
  SoftContact contact(box, corners, {HalfSpace::inclined(theta)}, model);
  MechanismState<double> state(box);
  const Vec3<double> normal = HalfSpace::inclined(theta).normal;
  const Vec3<double> center = normal * (h - 1e-3);  // corners 1 mm into the plane
  state.mutable_q() << std::cos(theta / 2), 0, std::sin(theta / 2), 0, center.x(), center.y(), center.z();
  const Vec3<double> downhill(std::cos(theta), 0, -std::sin(theta));
  SimulationOptions<double> options;
  options.contact = &contact;
  options.integrator_options.dt = 2e-4;
  options.sample_interval = 0.5;
  const auto result = simulate<double>(state, 2.0, nullptr, options);
  EXPECT_TRUE(result.ok()) << result.message;
  auto along = [&](int i) { return downhill.dot(result.trajectory.q[i].segment<3>(4)); };
  return {along(2), along(3), along(4)};
}

TEST(ContactSimulation, BoxSticksOnAnInclineWhenMuExceedsTanTheta) {
  const double theta = 0.5;
  const InclineRun run = box_on_incline(theta, std::tan(theta) + 0.01);
  // RBD.jl's bound: after 1 s of settling, less than 0.1 mm of motion over the next 0.5 s
  // (the viscoelastic spring holds the static friction force without creep).
  EXPECT_LT(std::abs(run.late_x - run.early_x), 1e-4);
  EXPECT_LT(std::abs(run.final_x - run.late_x), 1e-4);
}

TEST(ContactSimulation, BoxSlidesOnAnInclineWhenMuIsBelowTanTheta) {
  const double theta = 0.5;
  const InclineRun run = box_on_incline(theta, std::tan(theta) - 0.01);
  // Sliding accelerates at g (sin θ − μ cos θ) ≈ 0.086 m/s²: ≈ 0.04 m between 1 s and 1.5 s
  // and 0.06 m between 1.5 s and 2 s. Ask for half of the first.
  EXPECT_GT(run.late_x - run.early_x, 0.02);
  EXPECT_GT(run.final_x - run.late_x, run.late_x - run.early_x);  // still accelerating
}

}  // namespace
}  // namespace robodyn
