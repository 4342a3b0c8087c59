// The planar four-bar the loop-joint tests share: crank (1 m) at the origin and rocker pinned
// 2 m away on the ground, coupler closing the loop at the rocker's tip through a revolute loop
// joint; all joints about y, so it moves in the x–z plane (gravity along −z). With the
// default lengths it is a Grashof crank-rocker; a 0.3 m coupler and rocker cannot reach
// across. Each link is a 1 kg rod along its x axis.
#pragma once

#include "robodyn/model/mechanism_builder.h"

namespace robodyn::testing {

inline SpatialInertia<double> rod_inertia(double length) {
  Mat3<double> I = Mat3<double>::Zero();
  I(1, 1) = I(2, 2) = length * length / 12.0;
  I(0, 0) = 1e-3;
  return SpatialInertia<double>::from_com(1.0, Vec3<double>(length / 2, 0, 0), I);
}

inline Mechanism four_bar_mechanism(double coupler_length = 2.0, double rocker_length = 1.5) {
  MechanismBuilder b("four_bar");
  const BodyId crank = b.add_body("crank", rod_inertia(1.0));
  const BodyId coupler = b.add_body("coupler", rod_inertia(coupler_length));
  const BodyId rocker = b.add_body("rocker", rod_inertia(rocker_length));
  auto revolute = [&](const char* name, BodyId parent, BodyId child, Vec3<double> at) {
    JointSpec s;
    s.name = name;
    s.type = JointType::revolute;
    s.parent = parent;
    s.child = child;
    s.X_PJ.p = at;
    s.axis = Vec3<double>::UnitY();
    b.add_joint(s);
  };
  revolute("ground_crank", 0, crank, {0, 0, 0});
  revolute("crank_coupler", crank, coupler, {1, 0, 0});
  revolute("ground_rocker", 0, rocker, {2, 0, 0});
  LoopJoint l;
  l.name = "coupler_rocker";
  l.type = JointType::revolute;
  l.body1 = rocker;
  l.body2 = coupler;
  l.X_1J.p = Vec3<double>(rocker_length, 0, 0);
  l.X_2J.p = Vec3<double>(coupler_length, 0, 0);
  l.axis = Vec3<double>::UnitY();
  b.add_loop_joint(l);
  return b.build();
}

}  // namespace robodyn::testing
