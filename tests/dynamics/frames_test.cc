// Frames (frames.h) against finite differences of frame poses on random trees of every joint
// type, fixed and floating base: merged fixed-joint links become frames at random poses on
// their hosts, so every frame kind is covered. J v must equal the frame velocity, and the
// velocity must equal the central difference of X_WF along q(t) with q̇ from v (an
// oracle that uses only frame_pose). The hot path does not allocate; name look-ups of a
// merged link work and failed ones list frames.
#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "dynamics_test_util.h"
#include "models_dir.h"
#include "robodyn/dynamics/frames.h"
#include "robodyn/model/joint_kinematics.h"
#include "robodyn/model/urdf_mechanism.h"

namespace robodyn {
namespace {

constexpr double kStep = 1e-6;
constexpr FrameCoordinates kAll[] = {FrameCoordinates::world, FrameCoordinates::body,
                                     FrameCoordinates::world_aligned};

// q moved by t along v (q̇ from v, quaternions renormalized).
VecX<double> moved(const Mechanism& m, const VecX<double>& q, const VecX<double>& v, double t) {
  VecX<double> qdot(m.nq()), out(m.nq());
  for (const Joint& j : m.joints())
    velocity_to_configuration_derivative(j, q.data() + j.q_index, v.data() + j.v_index, qdot.data() + j.q_index);
  out = q + t * qdot;
  for (const Joint& j : m.joints()) normalize_configuration(j, out.data() + j.q_index);
  return out;
}

// Twist of frame f in coordinates c from central differences of its pose: Ṙ Rᵀ = [ω]×.
Vec6<double> finite_difference_velocity(const Mechanism& m, const MechanismState<double>& at, FrameId f,
                                        FrameCoordinates c) {
  MechanismState<double> s(m);
  s.set_q(moved(m, at.q(), at.v(), kStep));
  const Transform<double> Xp = frame_pose(s, f);
  s.set_q(moved(m, at.q(), at.v(), -kStep));
  const Transform<double> Xm = frame_pose(s, f);
  s.set_q(at.q());
  const Transform<double> X = frame_pose(s, f);
  const Mat3<double> W = (Xp.R - Xm.R) / (2 * kStep) * X.R.transpose();
  const Vec3<double> w(0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)), 0.5 * (W(1, 0) - W(0, 1)));
  const Vec3<double> pdot = (Xp.p - Xm.p) / (2 * kStep);
  Vec6<double> out;
  if (c == FrameCoordinates::world) out << w, pdot - w.cross(X.p);  // about the world origin
  if (c == FrameCoordinates::body) out << X.R.transpose() * w, X.R.transpose() * pdot;
  if (c == FrameCoordinates::world_aligned) out << w, pdot;
  return out;
}

void check_frames(const Mechanism& m, std::uint64_t seed) {
  ASSERT_GT(m.frames().size(), static_cast<size_t>(m.num_bodies())) << "no merged frames to test";
  MechanismState<double> state(m);
  std::mt19937 rng(seed);
  Mat6X<double> J(6, m.nv());
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jp(3, m.nv());
  for (int trial = 0; trial < 3; ++trial) {
    set_random_state(state, rng);
    for (FrameId f = 0; f < static_cast<FrameId>(m.frames().size()); ++f) {
      for (FrameCoordinates c : kAll) {
        const Vec6<double> fd = finite_difference_velocity(m, state, f, c);
        const Vec6<double> V = frame_velocity(state, f, c).vector();
        frame_jacobian(state, f, c, J);
        EXPECT_LT((V - fd).norm(), 1e-6 * (1 + fd.norm())) << m.frame(f).name << " " << frame_coordinates_name(c);
        EXPECT_LT((J * state.v() - V).norm(), 1e-11 * (1 + V.norm())) << m.frame(f).name;
      }
      // A point fixed in the frame: its world velocity is the world_aligned linear part moved.
      const Vec3<double> p_F(0.2, -0.1, 0.3);
      frame_point_jacobian(state, f, p_F, Jp);
      const Motion<double> Va = frame_velocity(state, f, FrameCoordinates::world_aligned);
      const Vec3<double> r = frame_pose(state, f).R * p_F;
      EXPECT_LT((Jp * state.v() - (Va.lin + Va.ang.cross(r))).norm(), 1e-11 * (1 + Va.lin.norm()));
    }
  }
}

TEST(Frames, RandomTreesFixedBaseMatchFiniteDifferences) {
  for (std::uint64_t seed : {11, 12, 13}) check_frames(testing::mixed_tree(seed, false), seed);
}

TEST(Frames, RandomTreesFloatingBaseMatchFiniteDifferences) {
  for (std::uint64_t seed : {14, 15}) check_frames(testing::mixed_tree(seed, true), seed);
}

// d/dt of the world_aligned frame velocity at constant v is the acceleration bias.
TEST(Frames, AccelerationBiasIsTheDerivativeOfTheVelocityAtConstantV) {
  const Mechanism m = testing::mixed_tree(16, true);
  MechanismState<double> state(m), s(m);
  std::mt19937 rng(16);
  set_random_state(state, rng);
  s.set_v(state.v());
  for (FrameId f = 0; f < static_cast<FrameId>(m.frames().size()); ++f) {
    s.set_q(moved(m, state.q(), state.v(), kStep));
    const Vec6<double> Vp = frame_velocity(s, f, FrameCoordinates::world_aligned).vector();
    s.set_q(moved(m, state.q(), state.v(), -kStep));
    const Vec6<double> Vm = frame_velocity(s, f, FrameCoordinates::world_aligned).vector();
    const Vec6<double> fd = (Vp - Vm) / (2 * kStep);
    EXPECT_LT((frame_acceleration_bias(state, f).vector() - fd).norm(), 1e-5 * (1 + fd.norm())) << m.frame(f).name;
  }
}

TEST(Frames, HotPathDoesNotAllocate) {
  const Mechanism m = testing::mixed_tree(17, true);
  MechanismState<double> state(m);
  std::mt19937 rng(17);
  set_random_state(state, rng);
  Mat6X<double> J(6, m.nv());
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jp(3, m.nv());
  const FrameId f = static_cast<FrameId>(m.frames().size()) - 1;
  double sink = 0;
  testing::AllocationCounter counter;
  for (int i = 0; i < 3; ++i) {
    state.invalidate();
    for (FrameCoordinates c : kAll) {
      frame_jacobian(state, f, c, J);
      sink += J(0, 0) + frame_velocity(state, f, c).ang[0];
    }
    frame_point_jacobian(state, f, Vec3<double>(0.1, 0.2, 0.3), Jp);
    sink += Jp(0, 0) + frame_pose(state, f).p[0] + frame_acceleration_bias(state, f).lin[0];
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(Frames, MergedLinksAreFoundByNameAndErrorsListFrames) {
  const Mechanism atlas =
      mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf", {.floating = true});
  // head_hokuyo_frame hangs from hokuyo_link by a fixed joint, itself fixed to the head.
  const FrameId sole = find_frame_or_body(atlas, "head_hokuyo_frame");
  ASSERT_GE(sole, atlas.num_bodies());
  const BodyId host = atlas.frame(sole).body;
  ASSERT_GT(atlas.frame(sole).X_BF.p.norm(), 1e-3);
  EXPECT_EQ(find_frame_or_body(atlas, "l_foot"), atlas.find_body("l_foot"));  // frame id == body id
  MechanismState<double> state(atlas);
  std::mt19937 rng(18);
  set_random_state(state, rng);
  // The frame's origin is off its host's: its world_aligned Jacobian differs from the host's.
  Mat6X<double> Jsole, Jfoot;
  frame_jacobian(state, sole, FrameCoordinates::world_aligned, Jsole);
  frame_jacobian(state, host, FrameCoordinates::world_aligned, Jfoot);
  EXPECT_EQ((Jsole.topRows<3>() - Jfoot.topRows<3>()).norm(), 0.0);
  EXPECT_GT((Jsole.bottomRows<3>() - Jfoot.bottomRows<3>()).norm(), 1e-3);
  try {
    atlas.find_body("head_hokuyo_frame");
    ADD_FAILURE() << "find_body accepted a frame";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("it is a frame on body '" + atlas.body(host).name + "'"), std::string::npos) << e.what();
  }
  try {
    find_frame_or_body(atlas, "head_hokuyo_fram");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("closest: head_hokuyo_frame"), std::string::npos) << e.what();
  }
  EXPECT_THROW(frame_pose(state, static_cast<FrameId>(atlas.frames().size())), Error);
  EXPECT_THROW(parse_frame_coordinates("local"), Error);
}

}  // namespace
}  // namespace robodyn
