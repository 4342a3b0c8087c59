// MechanismVisualizer on the project's URDFs: one node per body with its visuals, body world
// poses on set_configuration (checked against MechanismState), and trajectories as
// animations with interpolated keyframes.
#include <gtest/gtest.h>

#include <random>

#include "robodyn/common/error.h"
#include "robodyn/dynamics/mechanism_state.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/viz/commands.h"
#include "robodyn/viz/mechanism_visualizer.h"
#include "test_client.h"
#include "models_dir.h"

namespace viz = robodyn::viz;
using viz::Value;
using namespace std::chrono_literals;

namespace {

const std::string kModels = ROBODYN_MODELS_DIR;

viz::VisualizerOptions quiet() {
  viz::VisualizerOptions o;
  o.port = 0;
  o.log = [](viz::LogLevel, std::string_view) {};
  return o;
}

int count_type(const std::vector<viz::Message>& messages, const std::string& type) {
  int n = 0;
  for (const auto& m : messages) n += viz::decode(*m).at("type").as_string() == type;
  return n;
}

Eigen::Matrix4d matrix_of(const Value& set_transform) {
  Eigen::Matrix4d X;
  const auto& a = set_transform.at("matrix").as_array();
  for (int i = 0; i < 16; ++i) X.data()[i] = a[static_cast<std::size_t>(i)].as_number();
  return X;
}

}  // namespace

TEST(VizMechanism, AtlasVisualsBecomeOneNodePerBodyWithItsMeshes) {
  robodyn::UrdfMechanismOptions options;
  options.floating = true;
  const auto atlas = robodyn::mechanism_from_urdf(kModels + "/atlas/atlas.urdf", options);
  viz::Visualizer vis(quiet());
  viz::MechanismVisualizer mv(atlas, vis, "/atlas");
  EXPECT_TRUE(mv.warnings().empty()) << mv.warnings().front();
  EXPECT_EQ(mv.visuals_shown(), static_cast<int>(atlas.visuals().size()));
  EXPECT_GE(mv.visuals_shown(), 30);  // Atlas: one OBJ per link at least
  const auto replay = vis.replay_messages();
  EXPECT_EQ(count_type(replay, "set_object"), mv.visuals_shown());
  // Each visual's X_BG, plus each moving body's X_WB.
  EXPECT_EQ(count_type(replay, "set_transform"), mv.visuals_shown() + atlas.num_bodies() - 1);
  EXPECT_EQ(mv.body_path(1), "/atlas/" + atlas.body(1).name);
}

TEST(VizMechanism, SetConfigurationSendsEveryBodysWorldPose) {
  const auto acrobot = robodyn::mechanism_from_urdf(kModels + "/rbd_test_urdf/Acrobot.urdf");
  viz::Visualizer vis(quiet());
  viz::MechanismVisualizer mv(acrobot, vis);
  const std::size_t replay_size = vis.replay_messages().size();
  viz::testing::TestBrowser browser(vis.port());
  for (std::size_t i = 0; i < replay_size; ++i) ASSERT_TRUE(browser.read());
  robodyn::MechanismState<double> state(acrobot);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-3, 3);
  for (int k = 0; k < state.nq(); ++k) state.mutable_q()[k] = angle(rng);
  mv.set_configuration(state);
  for (robodyn::BodyId b = 1; b < acrobot.num_bodies(); ++b) {
    const auto m = browser.read();
    ASSERT_TRUE(m);
    EXPECT_EQ(m->at("path").as_string(), mv.body_path(b));
    // Sent as float64: equal to the state's pose up to the copy (exact).
    EXPECT_TRUE(matrix_of(*m).isApprox(viz::to_matrix(state.X_WB(b)), 1e-15));
  }
  EXPECT_THROW(mv.set_configuration(Eigen::VectorXd::Zero(acrobot.nq() + 1)), robodyn::Error);
}

TEST(VizMechanism, TrajectoryBecomesAnInterpolatedAnimation) {
  const auto acrobot = robodyn::mechanism_from_urdf(kModels + "/rbd_test_urdf/Acrobot.urdf");
  viz::Visualizer vis(quiet());
  viz::MechanismVisualizer mv(acrobot, vis);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(acrobot.nq()), q1 = Eigen::VectorXd::Constant(acrobot.nq(), 1.0);
  const viz::Animation anim = mv.animation({0.0, 1.0}, {q0, q1}, 30.0);
  EXPECT_EQ(anim.frame_count(), 31);
  const Value c = anim.to_command();
  ASSERT_NO_THROW(viz::validate_command(c));
  EXPECT_EQ(c.at("animations").as_array().size(), static_cast<std::size_t>(acrobot.num_bodies() - 1));
  // Frame 15 is t = 0.5 s: the pose of q = 0.5 (revolute joints interpolate linearly).
  robodyn::MechanismState<double> mid(acrobot);
  mid.set_q(0.5 * q1);
  const robodyn::BodyId last = acrobot.num_bodies() - 1;
  for (const auto& a : c.at("animations").as_array()) {
    if (a.at("path").as_string() != mv.body_path(last)) continue;
    const auto& position = a.at("clip").at("tracks").as_array().at(0);
    ASSERT_EQ(position.at("name").as_string(), ".position");
    const auto& key = position.at("keys").as_array().at(15);
    EXPECT_EQ(key.at("time").as_int(), 15);
    for (int i = 0; i < 3; ++i)  // 1e-12: the same double arithmetic on both sides
      EXPECT_NEAR(key.at("value").as_array()[static_cast<std::size_t>(i)].as_number(), mid.X_WB(last).p[i], 1e-12);
  }
  EXPECT_THROW(mv.animation({0.0, 1.0}, {q0}, 30.0), robodyn::Error);
  EXPECT_THROW(mv.animation({1.0, 0.0}, {q0, q1}, 30.0), robodyn::Error);
}
