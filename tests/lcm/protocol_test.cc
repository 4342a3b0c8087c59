// The lock-step protocol over memq:// in one process and one thread: SimulatorLink publishes a
// state, the ControllerNode (or a scripted fake controller) answers on the same transport,
// the link applies the answer. Checks exact torques, the watchdog (late, NaN, stale and
// ahead-of-time commands), start-up failure, and the node's exits and rejections.
#include <gtest/gtest.h>

#include <bot_core/utime_t.hpp>
#include <cmath>
#include <functional>

#include "allocation_counter.h"
#include "atlas_scene.h"
#include "robodyn/common/error.h"
#include "robodyn/lcm/lcm.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/pd_hold.h"
#include "robodyn/sim/standing.h"

namespace robodyn::lcm {
namespace {

struct Scene : testing::AtlasScene {
  const Mechanism& m = mechanism;
};

template <typename Message>
void publish(LcmTransport& t, const char* channel, const Message& msg) {
  std::vector<uint8_t> bytes(msg.getEncodedSize());
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  t.publish(channel, bytes.data(), static_cast<int>(bytes.size()));
}

SimulatorLinkOptions fast_options() {
  SimulatorLinkOptions o;
  o.timeout_ms = 20;
  o.startup_timeout_s = 0.3;
  o.max_logged_events = 0;
  return o;
}

TEST(Protocol, LockStepRoundTripGivesTheControllersTorque) {
  Scene s;
  PdHoldController pd = make_pd_hold(s.state, &s.contact);
  LcmTransport transport("memq://");
  MechanismState<double> node_state(s.m);
  ControllerNode node(transport, node_state,
                      [&](double t, MechanismState<double>& st, VecX<double>& tau) { pd.compute(t, st, tau); });
  SimulatorLink link(transport, s.m, fast_options());
  MechanismState<double> sim_state(s.m);
  sim_state.set_q(s.state.q());
  VecX<double> tau(s.m.nv()), expected(s.m.nv()), local(s.m.nv());
  for (int k = 0; k < 10; ++k) {
    sim_state.mutable_q()[7 + k] += 0.01;  // move so each tick's torque differs
    sim_state.mutable_v()[6 + k] = 0.1;
    ASSERT_TRUE(link.tick(k / 300.0, sim_state, tau)) << link.message();
    expected.setZero();
    pd.compute(0, node_state, expected);  // what the node computed from the float32 state
    EXPECT_EQ(tau.tail(30), expected.tail(30)) << "tick " << k;
    EXPECT_EQ(tau.head<6>(), Vec6<double>::Zero());
    local.setZero();
    pd.compute(0, sim_state, local);
    EXPECT_LT((tau - local).cwiseAbs().maxCoeff(), 1e-2) << "float32 rounding only";
  }
  EXPECT_EQ(link.commands_applied(), 10);
  EXPECT_EQ(link.late_commands(), 0);
  EXPECT_EQ(link.cycle_times().count(), 9);  // the start-up tick is not a cycle
  EXPECT_EQ(node.states_received(), 10);
  EXPECT_EQ(node.commands_sent(), 10);
  EXPECT_LT(link.cycle_summary().max_us, 1e5);
}

// liblcm's memq provider copies every message onto the heap; our side of a tick (conversions,
// encode, decode, the control law, the watchdog's bookkeeping) must add nothing to that.
TEST(Protocol, ATickAllocatesNothingBeyondLiblcmsOwnMessageCopies) {
  Scene s;
  PdHoldController pd = make_pd_hold(s.state, &s.contact);
  LcmTransport transport("memq://");
  // Baseline: what liblcm allocates to pass one message of each size through memq.
  std::vector<uint8_t> state_bytes, command_bytes;
  {
    const BotCoreCodec codec(s.m);
    bot_core::robot_state_t st;
    bot_core::atlas_command_t cmd;
    codec.init_state_message(st);
    codec.init_command_message(cmd);
    state_bytes.resize(st.getEncodedSize());
    command_bytes.resize(cmd.getEncodedSize());
  }
  LcmTransport baseline_transport("memq://");
  int delivered = 0;
  baseline_transport.subscribe("BASELINE", [&](const void*, int) { ++delivered; });
  auto pass = [&](const std::vector<uint8_t>& bytes) {
    baseline_transport.publish("BASELINE", bytes.data(), static_cast<int>(bytes.size()));
    baseline_transport.handle(100);
  };
  pass(state_bytes);
  pass(command_bytes);
  std::size_t baseline;
  {
    testing::AllocationCounter counter;
    pass(state_bytes);
    pass(command_bytes);
    baseline = counter.count();
  }
  ASSERT_EQ(delivered, 4);

  MechanismState<double> node_state(s.m);
  ControllerNode node(transport, node_state,
                      [&](double t, MechanismState<double>& st, VecX<double>& tau) { pd.compute(t, st, tau); });
  SimulatorLinkOptions o = fast_options();
  o.expected_ticks = 100;
  SimulatorLink link(transport, s.m, o);
  VecX<double> tau(s.m.nv());
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(link.tick(k / 300.0, s.state, tau));
  std::size_t per_tick = 0;
  for (int k = 3; k < 13; ++k) {
    testing::AllocationCounter counter;
    ASSERT_TRUE(link.tick(k / 300.0, s.state, tau));
    per_tick = std::max(per_tick, counter.count());
  }
  EXPECT_LE(per_tick, baseline) << "liblcm alone: " << baseline;
  RecordProperty("liblcm_memq_allocations_per_round_trip", static_cast<int>(baseline));
}

// A controller that answers each state with a command chosen by the test.
struct FakeController {
  LcmTransport* transport;
  BotCoreCodec codec;
  bot_core::robot_state_t state;
  bot_core::atlas_command_t cmd;
  std::function<void(int64_t utime, FakeController&)> answer;
  FakeController(LcmTransport& t, const Mechanism& m) : transport(&t), codec(m) {
    codec.init_command_message(cmd);
    t.subscribe(kStateChannel, [this](const void* data, int size) {
      state.decode(data, 0, size);
      answer(state.utime, *this);
    });
  }
  void send(int64_t utime, double effort) {
    for (double& e : cmd.effort) e = effort;
    cmd.utime = utime;
    publish(*transport, kCommandChannel, cmd);
  }
};

TEST(Protocol, WatchdogHoldsTheLastGoodCommand) {
  Scene s;
  LcmTransport transport("memq://");
  FakeController fake(transport, s.m);
  SimulatorLink link(transport, s.m, fast_options());
  VecX<double> tau(s.m.nv());
  int tick = 0;
  fake.answer = [&](int64_t utime, FakeController& f) {
    switch (tick) {
      case 0: f.send(utime, 1.0); break;                      // good
      case 1: break;                                          // silent → late
      case 2: f.send(utime, std::nan("")); break;             // NaN → rejected, late
      case 3: f.send(utime - 1, 5.0); f.send(utime, 2.0); break;  // a stale one, then the real one
      case 4: f.send(utime + 1, 9.0); break;                  // ahead of time → rejected
      default: f.send(utime, 3.0);
    }
  };
  const double expected[] = {1.0, 1.0, 1.0, 2.0, 2.0, 3.0};
  for (tick = 0; tick < 6; ++tick) {
    ASSERT_TRUE(link.tick(tick / 300.0, s.state, tau)) << link.message();
    EXPECT_EQ(tau[6], expected[tick]) << "tick " << tick;
    EXPECT_EQ(tau[35], expected[tick]) << "tick " << tick;
    EXPECT_TRUE(tau.allFinite());
  }
  EXPECT_EQ(link.commands_applied(), 3);
  EXPECT_EQ(link.late_commands(), 3);
  EXPECT_EQ(link.rejected_commands(), 2);
  EXPECT_EQ(link.stale_commands(), 1);
}

TEST(Protocol, GivesUpWhenTheControllerIsSilent) {
  Scene s;
  LcmTransport transport("memq://");
  SimulatorLink link(transport, s.m, fast_options());
  VecX<double> tau(s.m.nv());
  EXPECT_FALSE(link.tick(0.0, s.state, tau));
  EXPECT_NE(link.message().find("no command from the controller"), std::string::npos) << link.message();

  FakeController fake(transport, s.m);
  SimulatorLinkOptions o = fast_options();
  o.max_missed_in_a_row = 2;
  SimulatorLink link2(transport, s.m, o);
  int tick = 0;
  fake.answer = [&](int64_t utime, FakeController& f) {
    if (tick == 0) f.send(utime, 1.0);
  };
  bool ok = true;
  for (tick = 0; tick < 5 && ok; ++tick) ok = link2.tick(tick / 300.0, s.state, tau);
  EXPECT_FALSE(ok);
  EXPECT_EQ(tick, 4);  // ticks 1 and 2 held, tick 3 gave up
  EXPECT_NE(link2.message().find("stopped answering"), std::string::npos) << link2.message();
}

TEST(Protocol, NodeRejectsBadStatesAndStopsOnTheStopMessage) {
  Scene s;
  LcmTransport transport("memq://");
  MechanismState<double> node_state(s.m);
  int calls = 0;
  ControllerNode node(transport, node_state, [&](double, MechanismState<double>&, VecX<double>&) { ++calls; });
  int commands = 0;
  transport.subscribe(kCommandChannel, [&](const void*, int) { ++commands; });
  const BotCoreCodec codec(s.m);
  bot_core::robot_state_t msg;
  codec.init_state_message(msg);
  codec.to_message(0.0, s.state, VecX<double>::Zero(s.m.nv()), msg);
  msg.joint_name[0] = "bogus";
  publish(transport, kStateChannel, msg);
  EXPECT_TRUE(node.spin_once(100));
  EXPECT_EQ(node.rejected_states(), 1);
  EXPECT_EQ(calls, 0);
  EXPECT_NE(node.last_error().find("joint_name[0] is 'bogus'"), std::string::npos) << node.last_error();
  bot_core::utime_t stop;
  stop.utime = 0;
  publish(transport, kStopChannel, stop);
  EXPECT_EQ(node.run(), NodeExit::stop_message);
  EXPECT_EQ(commands, 0);
}

TEST(Protocol, NodeExitsWithoutStatesAndOnRequest) {
  Scene s;
  LcmTransport transport("memq://");
  MechanismState<double> node_state(s.m);
  ControllerNodeOptions o;
  o.startup_timeout_s = 0.2;
  ControllerNode node(transport, node_state, [](double, MechanismState<double>&, VecX<double>&) {}, o);
  EXPECT_EQ(node.run(), NodeExit::no_state);
  volatile std::sig_atomic_t stop = 1;
  EXPECT_EQ(node.run(&stop), NodeExit::stop_requested);
}

}  // namespace
}  // namespace robodyn::lcm
