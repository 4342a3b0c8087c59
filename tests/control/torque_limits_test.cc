// The URDF effort limits bind in the QP: a reaching task that asks for more than the arm can
// give gets torques at the limits, never beyond; with the limits switched off the same task
// exceeds them and the controller counts it.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "robodyn/control/control.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/model/urdf_parser.h"
#include "robodyn/sim/standing.h"
#include "models_dir.h"

namespace robodyn::control {
namespace {

// Fixed-base Atlas whose left-arm joints have effort limits of `effort` N m.
Mechanism weak_armed_atlas(double effort) {
  const std::string path = std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  // Each left-arm joint's <limit effort="…">: the first limit after the joint's opening tag.
  for (const char* name : {"elx", "ely", "shx", "shz", "mwx", "uwy", "lwy"}) {
    const std::size_t joint = xml.find(std::string("<joint name=\"l_arm_") + name + "\" type=");
    const std::string key = "<limit effort=\"";
    const std::size_t value = xml.find(key, joint) + key.size();
    xml.replace(value, xml.find('"', value) - value, std::to_string(effort));
  }
  return mechanism_from_urdf_document(parse_urdf_string(xml, path, {}));
}

struct ReachResult {
  VecX<double> tau;
  long violations;
  ControlOutcome outcome;
};

ReachResult reach_hard(const Mechanism& atlas, bool torque_limits) {
  MechanismState<double> state(atlas);
  set_atlas_nominal_configuration(state);
  MomentumBasedController qp(atlas, {.torque_limits = torque_limits});
  auto hand = std::make_shared<PointAccelerationTask>(atlas, atlas.find_body("l_hand"), Vec3<double>::Zero());
  hand->set_desired(Vec3<double>(0, 0, 200.0));  // 20 g upward
  qp.add_task(hand, 1.0);
  ReachResult r{VecX<double>::Zero(atlas.nv()), 0, ControlOutcome::not_run};
  qp.compute(0.0, state, r.tau);
  r.violations = qp.limit_violations();
  r.outcome = qp.outcome();
  return r;
}

TEST(TorqueLimits, TheQpKeepsEveryTorqueWithinTheUrdfEffort) {
  const double limit = 20.0;
  const Mechanism atlas = weak_armed_atlas(limit);
  int limited = 0;
  for (const Joint& j : atlas.joints())
    if (j.name.rfind("l_arm_", 0) == 0) {
      EXPECT_DOUBLE_EQ(j.limits.effort[0], limit) << j.name;
      ++limited;
    }
  ASSERT_EQ(limited, 7);

  const ReachResult unlimited = reach_hard(atlas, false);
  ASSERT_EQ(unlimited.outcome, ControlOutcome::solved);
  EXPECT_GT(unlimited.violations, 0);
  double worst = 0;
  for (const Joint& j : atlas.joints())
    if (j.nv == 1) worst = std::max(worst, std::abs(unlimited.tau[j.v_index]) / j.limits.effort[0]);
  EXPECT_GT(worst, 1.5) << "the task should ask for more than the arm can give";

  const ReachResult limited_run = reach_hard(atlas, true);
  ASSERT_EQ(limited_run.outcome, ControlOutcome::solved);
  EXPECT_EQ(limited_run.violations, 0);
  int at_limit = 0;
  for (const Joint& j : atlas.joints()) {
    if (j.nv != 1) continue;
    EXPECT_LE(std::abs(limited_run.tau[j.v_index]), j.limits.effort[0] + 1e-6) << j.name;
    if (std::abs(limited_run.tau[j.v_index]) > j.limits.effort[0] - 1e-6) ++at_limit;
  }
  EXPECT_GT(at_limit, 0);
}

}  // namespace
}  // namespace robodyn::control
