// A genuinely singular model (a massless leaf on a revolute joint) loads with a warning, and every
// dynamics call that would divide by its zero pivot throws an error naming the joint, never NaN;
// a massless link whose subtree has mass is regular and its dynamics agree between ABA and the
// mass-matrix factorization.
#include <gtest/gtest.h>

#include <random>

#include "robodyn/dynamics/dynamics.h"
#include "robodyn/dynamics/forward_dynamics_derivatives.h"
#include "robodyn/model/urdf_mechanism.h"

namespace robodyn {
namespace {

Mechanism from_text(const std::string& xml, bool floating = false) {
  UrdfMechanismOptions options;
  options.floating = floating;
  options.parse.use_package_path_environment = false;
  return mechanism_from_urdf_document(parse_urdf_string(xml, "t.urdf", options.parse), options);
}

const char* kMasslessLeaf = R"(<robot name="r">
  <link name="arm"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="finger"/>
  <joint name="knuckle" type="continuous"><parent link="arm"/><child link="finger"/><axis xyz="0 1 0"/></joint>
</robot>)";

template <typename F>
void expect_error_naming(const std::string& joint, F&& call) {
  try {
    call();
    ADD_FAILURE() << "expected an error naming joint '" << joint << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("joint '" + joint + "'"), std::string::npos) << e.what();
  }
}

TEST(SingularModel, DynamicsThrowNamingTheJoint) {
  for (bool floating : {false, true}) {
    const Mechanism m = from_text(kMasslessLeaf, floating);
    ASSERT_EQ(m.warnings().size(), 1u);
    EXPECT_NE(m.warnings()[0].find("joint 'knuckle'"), std::string::npos) << m.warnings()[0];
    MechanismState<double> state(m);
    std::mt19937 rng(3);
    set_random_state(state, rng);
    DynamicsResult<double> result(m);
    const VecX<double> tau = VecX<double>::Zero(m.nv());
    expect_error_naming("knuckle", [&] { forward_dynamics_aba(state, result, tau); });
    expect_error_naming("knuckle", [&] { forward_dynamics_cholesky(state, result, tau); });
    ForwardDynamicsDerivatives<double> derivatives(m);
    expect_error_naming("knuckle", [&] { forward_dynamics_derivatives(state, tau, derivatives); });
    // The mass matrix itself is fine (no division): its row of the finger is zero.
    mass_matrix(state, result.mass_matrix);
    EXPECT_TRUE(result.mass_matrix.allFinite());
  }
}

TEST(SingularModel, MasslessLinkWithMassBeyondIsRegular) {
  // A floating massless torso with two massive legs on hinges at different places: each
  // joint, the floating one included, sees mass beyond it. (With one leg only the model is
  // genuinely singular: the torso could turn about the hinge without moving any mass.)
  const Mechanism m = from_text(R"(<robot name="r">
  <link name="torso"/>
  <link name="left"><inertial><origin xyz="0 0 -0.3"/><mass value="2"/>
    <inertia ixx="0.1" iyy="0.1" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="right"><inertial><origin xyz="0 0 -0.3"/><mass value="2"/>
    <inertia ixx="0.1" iyy="0.1" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="left_hip" type="continuous"><parent link="torso"/><child link="left"/><origin xyz="0 0.1 0"/>
    <axis xyz="0 1 0"/></joint>
  <joint name="right_hip" type="continuous"><parent link="torso"/><child link="right"/><origin xyz="0 -0.1 0"/>
    <axis xyz="1 0 0"/></joint>
</robot>)",
                                /*floating=*/true);
  EXPECT_TRUE(m.warnings().empty()) << m.warnings().front();
  MechanismState<double> state(m);
  std::mt19937 rng(5);
  set_random_state(state, rng);
  DynamicsResult<double> aba(m), cholesky(m);
  const VecX<double> tau = VecX<double>::Random(m.nv());
  forward_dynamics_aba(state, aba, tau);
  forward_dynamics_cholesky(state, cholesky, tau);
  ASSERT_TRUE(aba.vdot.allFinite());
  EXPECT_LT((aba.vdot - cholesky.vdot).norm(), 1e-9 * (1 + cholesky.vdot.norm()));
}

}  // namespace
}  // namespace robodyn
