// A run whose state reaches a singular articulated inertia mid-run has diverged (status
// diverged, the last good state kept), while a model that is singular where it starts is the
// caller's error (the dynamics' SingularJointError). The model: a point mass sliding along a
// massless arm that turns about z; the turning joint's articulated inertia is m·r², zero when
// the mass crosses the axis — which the slide reaches exactly at a step boundary.
#include <gtest/gtest.h>

#include "robodyn/dynamics/singular_joint.h"
#include "robodyn/model/mechanism_builder.h"
#include "robodyn/sim/sim.h"

namespace robodyn {
namespace {

Mechanism sliding_mass() {
  MechanismBuilder b("sliding_mass");
  b.set_gravity(Vec3<double>(0, 0, -9.81));  // along the turning axis: does no work
  const BodyId arm = b.add_body("arm", SpatialInertia<double>());
  const BodyId mass = b.add_body("mass", SpatialInertia<double>::from_com(1.0, Vec3<double>::Zero(), Mat3<double>::Zero()));
  b.add_joint(JointSpec{.name = "turn", .type = JointType::revolute, .parent = 0, .child = arm, .axis = Vec3<double>::UnitZ()});
  b.add_joint(JointSpec{.name = "slide", .type = JointType::prismatic, .parent = arm, .child = mass, .axis = Vec3<double>::UnitX()});
  return b.build(BuildOptions{.strict_inertia = false});  // singular at q = 0, where it is checked
}

TEST(SingularDivergence, ReachingASingularStateMidRunIsADivergence) {
  const Mechanism m = sliding_mass();
  MechanismState<double> s(m);
  VecX<double> q = VecX<double>::Zero(m.nq()), v = VecX<double>::Zero(m.nv());
  q[1] = 0.5;   // the mass half a metre out…
  v[1] = -1.0;  // …moving to the axis, reached at t = 0.5 s, a multiple of the step
  s.set_q(q);
  s.set_v(v);
  SimulationOptions<double> o;
  o.integrator = IntegratorKind::rk4;
  o.integrator_options.dt = 1.0 / 64;
  o.record = false;
  const auto r = simulate(s, 1.0, static_cast<Controller<double>*>(nullptr), o);
  EXPECT_EQ(r.status, SimulationStatus::diverged) << r.message;
  EXPECT_NE(r.message.find("joint 'turn'"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("diverged at t = 0.4"), std::string::npos) << r.message;
  EXPECT_TRUE(s.q().allFinite() && s.v().allFinite());
}

TEST(SingularDivergence, AModelSingularWhereItStartsIsAnError) {
  const Mechanism m = sliding_mass();
  MechanismState<double> s(m);  // q = 0: the mass on the axis
  SimulationOptions<double> o;
  o.integrator = IntegratorKind::rk4;
  o.integrator_options.dt = 1.0 / 64;
  EXPECT_THROW(simulate(s, 0.1, static_cast<Controller<double>*>(nullptr), o), SingularJointError);
}

}  // namespace
}  // namespace robodyn
