// BotCoreCodec on Atlas: state → robot_state_t → bytes → robot_state_t → state (float32
// joints bit for bit, the base pose and twist in the world-aligned convention checked against
// the world twist), τ → atlas_command_t → τ exactly and the full control law, bad messages
// rejected with their field named, and no allocation once the messages are sized.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "allocation_counter.h"
#include "robodyn/common/error.h"
#include "robodyn/lcm/lcm.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/standing.h"
#include "models_dir.h"

namespace robodyn::lcm {
namespace {

const Mechanism& atlas() {
  static const Mechanism m = mechanism_from_urdf(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf", {.floating = true});
  return m;
}

// Nominal stance, a turned and moving base, joint motion.
void moving_state(MechanismState<double>& state, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  set_atlas_nominal_configuration(state);
  VecX<double>& q = state.mutable_q();
  Vec4<double> quat(1 + 0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng));
  q.head<4>() = quat.normalized();
  q.segment<3>(4) = Vec3<double>(u(rng), u(rng), 0.85 + 0.1 * u(rng));
  for (int i = 7; i < q.size(); ++i) q[i] += 0.2 * u(rng);
  VecX<double>& v = state.mutable_v();
  for (int i = 0; i < v.size(); ++i) v[i] = u(rng);
}

template <typename Message>
std::vector<uint8_t> encode(const Message& msg) {
  std::vector<uint8_t> bytes(msg.getEncodedSize());
  EXPECT_EQ(msg.encode(bytes.data(), 0, static_cast<int>(bytes.size())), static_cast<int>(bytes.size()));
  return bytes;
}

TEST(Codec, AtlasJointsAreTheOneDofJointsInTreeOrder) {
  const BotCoreCodec codec(atlas());
  EXPECT_TRUE(codec.floating());
  ASSERT_EQ(codec.num_joints(), 30);
  for (int i = 0; i < 30; ++i) {
    EXPECT_EQ(codec.joint_names()[i], atlas().joint(i + 1).name);
    EXPECT_EQ(codec.v_index()[i], 6 + i);
    EXPECT_EQ(codec.q_index()[i], 7 + i);
  }
}

TEST(Codec, StateRoundTripThroughBytes) {
  const BotCoreCodec codec(atlas());
  MechanismState<double> state(atlas()), back(atlas());
  moving_state(state, 1);
  VecX<double> tau = VecX<double>::LinSpaced(atlas().nv(), -50, 50);
  bot_core::robot_state_t msg, decoded;
  codec.init_state_message(msg);
  const double t = 1.234567891;
  codec.to_message(t, state, tau, msg);
  const std::vector<uint8_t> bytes = encode(msg);
  ASSERT_EQ(decoded.decode(bytes.data(), 0, static_cast<int>(bytes.size())), static_cast<int>(bytes.size()));
  EXPECT_EQ(decoded.utime, 1234567);
  EXPECT_EQ(decoded.num_joints, 30);
  for (int i = 0; i < 30; ++i) {
    EXPECT_EQ(decoded.joint_name[i], atlas().joint(i + 1).name);
    // float32 fields: exactly the rounded doubles.
    EXPECT_EQ(decoded.joint_position[i], static_cast<float>(state.q()[7 + i]));
    EXPECT_EQ(decoded.joint_velocity[i], static_cast<float>(state.v()[6 + i]));
    EXPECT_EQ(decoded.joint_effort[i], static_cast<float>(tau[6 + i]));
  }
  // The pose is the pelvis in the world; the twist is its velocity in a world-aligned frame at
  // the pelvis origin: angular ω_W, linear = ṗ = v_O + ω × p from the world twist about O.
  const BodyId pelvis = atlas().find_body("pelvis");
  const Transform<double>& X = state.X_WB(pelvis);
  const Motion<double>& V = state.V_WB(pelvis);
  const Vec3<double> pdot = V.lin + V.ang.cross(X.p);
  const auto& d = decoded;
  EXPECT_LT((Vec3<double>(d.pose.translation.x, d.pose.translation.y, d.pose.translation.z) - X.p).norm(), 1e-15);
  const Vec4<double> quat(d.pose.rotation.w, d.pose.rotation.x, d.pose.rotation.y, d.pose.rotation.z);
  EXPECT_LT((quaternion_to_rotation(quat) - X.R).norm(), 1e-14);
  EXPECT_LT((Vec3<double>(d.twist.angular_velocity.x, d.twist.angular_velocity.y, d.twist.angular_velocity.z) - V.ang).norm(), 1e-13);
  EXPECT_LT((Vec3<double>(d.twist.linear_velocity.x, d.twist.linear_velocity.y, d.twist.linear_velocity.z) - pdot).norm(), 1e-13);

  EXPECT_NEAR(codec.from_message(decoded, back), 1.234567, 1e-12);
  EXPECT_LT((back.q().head<7>() - state.q().head<7>()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((back.v().head<6>() - state.v().head<6>()).cwiseAbs().maxCoeff(), 1e-13);
  // Joints: float32 rounding only (relative 2⁻²⁴ ≈ 6e-8).
  EXPECT_LT((back.q().tail(30) - state.q().tail(30)).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((back.v().tail(30) - state.v().tail(30)).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((back.X_WB(atlas().find_body("l_foot")).p - state.X_WB(atlas().find_body("l_foot")).p).norm(), 1e-6);
}

TEST(Codec, PureTorqueCommandRoundTripsExactly) {
  const BotCoreCodec codec(atlas());
  MechanismState<double> state(atlas());
  moving_state(state, 2);
  VecX<double> tau = VecX<double>::Zero(atlas().nv());
  for (int i = 6; i < tau.size(); ++i) tau[i] = std::sin(i) * 100.0 + 1e-9 * i;
  bot_core::atlas_command_t msg, decoded;
  codec.init_command_message(msg);
  codec.torque_command(42, tau, msg);
  const std::vector<uint8_t> bytes = encode(msg);
  ASSERT_GT(decoded.decode(bytes.data(), 0, static_cast<int>(bytes.size())), 0);
  EXPECT_EQ(decoded.utime, 42);
  EXPECT_EQ(decoded.desired_controller_period_ms, 1);
  for (int i = 0; i < 30; ++i) {
    EXPECT_EQ(decoded.joint_names[i], atlas().joint(i + 1).name);
    EXPECT_EQ(decoded.k_effort[i], 255);
    EXPECT_EQ(decoded.ff_f_d[i], 1.0);
    EXPECT_EQ(decoded.k_q_p[i], 0.0);
  }
  EXPECT_NO_THROW(codec.check_command(decoded));
  VecX<double> out = VecX<double>::Constant(atlas().nv(), 7.0);
  codec.apply_command(decoded, state, VecX<double>::Zero(atlas().nv()), 1.0 / 300, out);
  EXPECT_EQ(out.head<6>(), Vec6<double>::Zero());
  EXPECT_EQ(out.tail(30), tau.tail(30));  // bit for bit: 255/255 = 1 and ff_f_d = 1
}

TEST(Codec, FullControlLaw) {
  const BotCoreCodec codec(atlas());
  MechanismState<double> state(atlas());
  moving_state(state, 3);
  bot_core::atlas_command_t m;
  codec.init_command_message(m);
  VecX<double> f = VecX<double>::LinSpaced(atlas().nv(), 1, 2);
  for (int i = 0; i < 30; ++i) {
    m.position[i] = 0.1 * i;
    m.velocity[i] = -0.05 * i;
    m.effort[i] = 3.0 + i;
    m.k_q_p[i] = 100;
    m.k_q_i[i] = 10;
    m.k_qd_p[i] = 5;
    m.k_f_p[i] = 0.5;
    m.ff_qd[i] = 0.25;
    m.ff_qd_d[i] = 0.125;
    m.ff_f_d[i] = 0.75;
    m.ff_const[i] = -2;
    m.k_effort[i] = static_cast<uint8_t>(i * 8);
  }
  VecX<double> tau(atlas().nv());
  const double dt = 0.004;
  codec.apply_command(m, state, f, dt, tau);
  for (int i = 0; i < 30; ++i) {
    const double q = state.q()[7 + i], qd = state.v()[6 + i], e = m.position[i] - q;
    const double expected = (i * 8 / 255.0) * (-2 + 100 * e + 10 * e * dt + 5 * (m.velocity[i] - qd) +
                                               0.5 * (m.effort[i] - f[6 + i]) + 0.25 * qd + 0.125 * m.velocity[i] +
                                               0.75 * m.effort[i]);
    EXPECT_NEAR(tau[6 + i], expected, 1e-12 * (1 + std::abs(expected))) << i;
  }
}

TEST(Codec, BadStatesAreRejectedWithTheFieldNamed) {
  const BotCoreCodec codec(atlas());
  MechanismState<double> state(atlas()), target(atlas());
  moving_state(state, 4);
  target.set_zero();
  const VecX<double> q0 = target.q();
  bot_core::robot_state_t msg;
  codec.init_state_message(msg);
  codec.to_message(0.5, state, VecX<double>::Zero(atlas().nv()), msg);

  bot_core::robot_state_t fewer = msg;
  fewer.num_joints = 29;
  fewer.joint_name.pop_back();
  fewer.joint_position.pop_back();
  fewer.joint_velocity.pop_back();
  fewer.joint_effort.pop_back();
  try {
    codec.from_message(fewer, target);
    FAIL() << "a state with 29 joints was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("29 joints; expected 30"), std::string::npos) << e.what();
  }
  bot_core::robot_state_t renamed = msg;
  std::swap(renamed.joint_name[3], renamed.joint_name[4]);
  try {
    codec.from_message(renamed, target);
    FAIL() << "swapped joint names were accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("joint_name[3] is '" + msg.joint_name[4] + "'"), std::string::npos) << e.what();
  }
  bot_core::robot_state_t nan = msg;
  nan.joint_velocity[7] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(codec.from_message(nan, target), Error);
  bot_core::robot_state_t zero_quat = msg;
  zero_quat.pose.rotation = {0, 0, 0, 0};
  EXPECT_THROW(codec.from_message(zero_quat, target), Error);
  bot_core::robot_state_t huge = msg;  // finite, but the rotation into the base frame overflows
  huge.pose.rotation = {0.9238795325112867, 0, 0, 0.3826834323650898};  // 45° about z
  huge.twist.angular_velocity = {1.7e308, 1.7e308, 0};  // ω_B.x = (1.7 + 1.7)·0.707e308 = inf
  try {
    codec.from_message(huge, target);
    FAIL() << "a twist that overflows was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("too large"), std::string::npos) << e.what();
  }
  EXPECT_EQ(target.q(), q0);  // nothing was written
}

TEST(Codec, BadCommandsAreRejected) {
  const BotCoreCodec codec(atlas());
  bot_core::atlas_command_t msg;
  codec.init_command_message(msg);
  bot_core::atlas_command_t nan = msg;
  nan.effort[12] = std::nan("");
  try {
    codec.check_command(nan);
    FAIL() << "NaN effort accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("effort[12] is not finite"), std::string::npos) << e.what();
  }
  bot_core::atlas_command_t inf = msg;
  inf.k_q_p[0] = INFINITY;
  EXPECT_THROW(codec.check_command(inf), Error);
  bot_core::atlas_command_t wrong = msg;
  wrong.joint_names[0] = "not_a_joint";
  EXPECT_THROW(codec.check_command(wrong), Error);
  bot_core::atlas_command_t short_msg = msg;
  short_msg.num_joints = 3;
  EXPECT_THROW(codec.check_command(short_msg), Error);
}

// A joint name whose length field is 0 makes lcm-gen's decoder call assign(p, -1), which throws
// std::length_error; the bounded decode reports it as robodyn::Error (found by fuzzing).
TEST(Codec, AZeroStringLengthIsARobodynError) {
  const BotCoreCodec codec(atlas());
  bot_core::atlas_command_t msg;
  codec.init_command_message(msg);
  std::vector<uint8_t> bytes = encode(msg);
  constexpr int kFirstNameLength = 8 + 8 + 4;  // after the fingerprint, utime and num_joints
  std::fill(bytes.begin() + kFirstNameLength, bytes.begin() + kFirstNameLength + 4, 0);
  try {
    decode_bounded(bytes.data(), static_cast<int>(bytes.size()), codec.num_joints(), msg);
    FAIL() << "a zero string length was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("length field is zero or negative"), std::string::npos) << e.what();
  }
}

TEST(Codec, NoAllocationAfterTheFirstMessage) {
  const BotCoreCodec codec(atlas());
  MechanismState<double> state(atlas()), back(atlas());
  VecX<double> tau = VecX<double>::Zero(atlas().nv()), out(atlas().nv());
  bot_core::robot_state_t msg, decoded;
  bot_core::atlas_command_t cmd, cmd_decoded;
  codec.init_state_message(msg);
  codec.init_command_message(cmd);
  std::vector<uint8_t> sbuf(msg.getEncodedSize()), cbuf(cmd.getEncodedSize());
  std::size_t allocations = 0;
  for (int k = 0; k < 3; ++k) {
    moving_state(state, 10 + k);
    testing::AllocationCounter counter;
    codec.to_message(k * 0.01, state, tau, msg);
    const int n = msg.encode(sbuf.data(), 0, static_cast<int>(sbuf.size()));
    decoded.decode(sbuf.data(), 0, n);
    codec.from_message(decoded, back);
    codec.torque_command(decoded.utime, back.v(), cmd);
    const int c = cmd.encode(cbuf.data(), 0, static_cast<int>(cbuf.size()));
    cmd_decoded.decode(cbuf.data(), 0, c);
    codec.check_command(cmd_decoded);
    codec.apply_command(cmd_decoded, back, tau, 1.0 / 300, out);
    if (k > 0) allocations += counter.count();  // the first decode sizes the messages
  }
  EXPECT_EQ(allocations, 0u);
}

TEST(Transport, RequiresAnExplicitUrlAndReportsBadOnes) {
  try {
    LcmTransport t("");
    FAIL() << "an empty URL was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("explicit URL is required"), std::string::npos) << e.what();
  }
  try {
    LcmTransport t("nosuchprovider://x");
    FAIL() << "a bad URL was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create 'nosuchprovider://x'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace robodyn::lcm
