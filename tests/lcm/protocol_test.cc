// The protocol over memq:// in one process and one thread: SimulatorLink publishes a state,
// the ControllerNode (or a scripted fake controller) answers on the same transport, the link
// applies the answer. Lock step: exact torques, the watchdog (missing, NaN, stale, duplicate,
// out-of-order and ahead-of-time commands), losing the controller and getting it back.
// Real time: on-time and late answers on the wall clock. The node: bad states, typed stop
// messages, newest-state-first, its exits.
#include <gtest/gtest.h>

#include <bot_core/utime_t.hpp>
#include <cmath>
#include <functional>
#include <limits>

#include "allocation_counter.h"
#include "robodyn/common/error.h"
#include "robodyn/lcm/lcm.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/scenarios/atlas_scene.h"
#include "robodyn/scenarios/process.h"
#include "robodyn/sim/effort_limits.h"
#include "robodyn/sim/pd_hold.h"
#include "robodyn/sim/standing.h"
#include "models_dir.h"

namespace robodyn::lcm {
namespace {

struct Scene : scenarios::AtlasScene {
  Scene() : scenarios::AtlasScene(std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf") {}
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
  o.lock_step = true;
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
  EXPECT_EQ(link.deadline_misses(), 0);
  EXPECT_EQ(link.round_trip_times().count(), 10);
  EXPECT_EQ(node.states_received(), 10);
  EXPECT_EQ(node.commands_sent(), 10);
  EXPECT_LT(link.round_trip_times().summary(0).max_us, 1e5);
  EXPECT_EQ(link.command_ages().summary(0).max_us, 0);  // lock step: every command answers this tick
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
  int64_t utime_of_tick4 = 0;
  fake.answer = [&](int64_t utime, FakeController& f) {
    switch (tick) {
      case 0: f.send(utime, 1.0); break;                          // good
      case 1: break;                                              // silent → missing
      case 2: f.send(utime, std::nan("")); break;                 // NaN → rejected
      case 3: f.send(utime - 1, 5.0); f.send(utime, 2.0); break;  // a never-sent past utime (stale), then the real one
      case 4: utime_of_tick4 = utime; f.send(utime + 1, 9.0); break;  // ahead of time → rejected
      case 6:
        f.send(utime_of_tick4, 8.0);  // tick 4 was never answered, but tick 5 was: out of order
        f.send(utime, 4.0);
        f.send(utime, 6.0);  // a second answer: duplicate
        break;
      default: f.send(utime, 3.0);
    }
  };
  const double expected[] = {1.0, 1.0, 1.0, 2.0, 2.0, 3.0, 4.0};
  for (tick = 0; tick < 7; ++tick) {
    ASSERT_TRUE(link.tick(tick / 300.0, s.state, tau)) << link.message();
    EXPECT_EQ(tau[6], expected[tick]) << "tick " << tick;
    EXPECT_EQ(tau[35], expected[tick]) << "tick " << tick;
    EXPECT_TRUE(tau.allFinite());
  }
  transport.drain();  // the last duplicate came after the link had what it waited for
  EXPECT_EQ(link.commands_applied(), 4);
  EXPECT_EQ(link.deadline_misses(), 3);  // lock step: ticks 1, 2 and 4 had no good command in time
  EXPECT_EQ(link.rejected_commands(), 2);
  EXPECT_EQ(link.stale_commands(), 1);
  EXPECT_EQ(link.out_of_order_commands(), 1);
  EXPECT_EQ(link.duplicate_commands(), 1);
  EXPECT_FALSE(link.controller_lost());
}

TEST(Protocol, StartUpFailsWhenTheControllerNeverAnswers) {
  Scene s;
  LcmTransport transport("memq://");
  SimulatorLink link(transport, s.m, fast_options());
  VecX<double> tau(s.m.nv());
  EXPECT_FALSE(link.tick(0.0, s.state, tau));
  EXPECT_NE(link.message().find("no command from the controller"), std::string::npos) << link.message();
}

// The controller falls silent: after max_missed_in_a_row ticks the local law takes over and
// the run goes on; when it answers again its commands are applied again.
TEST(Protocol, LockStepLosesTheControllerToTheLocalHoldAndGetsItBack) {
  Scene s;
  LcmTransport transport("memq://");
  FakeController fake(transport, s.m);
  SimulatorLinkOptions o = fast_options();
  o.max_missed_in_a_row = 2;
  o.fallback = [](double, MechanismState<double>&, VecX<double>& tau) { tau.setConstant(-7.0); };
  SimulatorLink link(transport, s.m, o);
  VecX<double> tau(s.m.nv());
  int tick = 0;
  fake.answer = [&](int64_t utime, FakeController& f) {
    if (tick == 0 || tick >= 6) f.send(utime, 1.0 + tick);
  };
  const double expected[] = {1.0, 1.0, 1.0, -7.0, -7.0, -7.0, 7.0, 8.0};
  for (tick = 0; tick < 8; ++tick) {
    ASSERT_TRUE(link.tick(tick / 300.0, s.state, tau)) << link.message();
    EXPECT_EQ(tau[10], expected[tick]) << "tick " << tick;
  }
  EXPECT_EQ(link.controller_losses(), 1);
  EXPECT_DOUBLE_EQ(link.controller_lost_at(), 3 / 300.0);    // the third tick in a row without a command
  EXPECT_DOUBLE_EQ(link.controller_regained_at(), 6 / 300.0);  // its answer came during tick 6
  EXPECT_EQ(link.ticks_without_controller(), 3);             // ticks 3, 4, 5
  EXPECT_FALSE(link.controller_lost());
}

// Real time over memq in one thread: the fake answers during the link's wait for the next
// tick, i.e. before that tick's deadline. Answering each state at once is on time (applied
// one tick later); answering each state only when the next one arrives (1–2 periods late)
// misses every deadline and the robot's torque lags two ticks behind.
TEST(Protocol, RealTimeCountsMissesAndLateCommandsOnTheWallClock) {
  Scene s;
  for (const bool late : {false, true}) {
    LcmTransport transport("memq://");
    FakeController fake(transport, s.m);
    SimulatorLinkOptions o = fast_options();
    o.lock_step = false;
    o.timeout_ms = 200;
    o.expected_ticks = 40;
    SimulatorLink link(transport, s.m, o);
    VecX<double> tau(s.m.nv());
    int64_t previous = -1;
    fake.answer = [&](int64_t utime, FakeController& f) {
      const double k = std::round(utime * 1e-6 * 300.0);
      if (!late || utime == 0) {
        f.send(utime, k);  // the start-up answer is always at once
        return;
      }
      if (previous >= 0) f.send(previous, std::round(previous * 1e-6 * 300.0));
      previous = utime;
    };
    const int ticks = 30;
    for (int k = 0; k < ticks; ++k) {
      ASSERT_TRUE(link.tick(k / 300.0, s.state, tau)) << link.message();
      const double expected = late ? std::max(0, k - 2) : std::max(0, k - 1);
      EXPECT_EQ(tau[6], expected) << (late ? "late" : "on time") << ", tick " << k;
    }
    if (late) {
      EXPECT_EQ(link.deadline_misses(), ticks - 2);  // every tick from the second on
      // Arrived within the following period (all but the last, unless the machine stalls us
      // past a deadline, when the command arrives in the drain after it).
      EXPECT_GE(link.late_commands(), (ticks - 3) / 2);
      EXPECT_LE(link.late_commands(), ticks - 3);
      EXPECT_EQ(link.command_ages().summary(0).median_us, 2);
    } else {
      EXPECT_EQ(link.deadline_misses(), 0);
      EXPECT_EQ(link.late_commands(), 0);
      EXPECT_EQ(link.command_ages().summary(0).max_us, 1);
    }
    EXPECT_EQ(link.rejected_commands() + link.stale_commands() + link.duplicate_commands(), 0);
  }
}

// Malformed datagrams, a forged joint count of 10⁸ (which the generated decoder would size
// gigabytes for) and commands for states never sent are rejected, counted, never applied.
TEST(Protocol, MalformedAndForgedCommandsAreRejectedWithoutAllocating) {
  Scene s;
  LcmTransport transport("memq://");
  FakeController fake(transport, s.m);
  SimulatorLink link(transport, s.m, fast_options());
  VecX<double> tau(s.m.nv());
  int tick = 0;
  fake.answer = [&](int64_t utime, FakeController& f) {
    if (tick == 1) {
      // 24 bytes: atlas_command_t's fingerprint, a utime, num_joints = 10⁸ and 4 bytes.
      std::vector<uint8_t> bomb(24, 0);
      const uint64_t hash = static_cast<uint64_t>(bot_core::atlas_command_t::getHash());
      for (int i = 0; i < 8; ++i) bomb[i] = static_cast<uint8_t>(hash >> (56 - 8 * i));
      for (int i = 0; i < 8; ++i) bomb[8 + i] = static_cast<uint8_t>(static_cast<uint64_t>(utime) >> (56 - 8 * i));
      const uint32_t n = 100000000;
      for (int i = 0; i < 4; ++i) bomb[16 + i] = static_cast<uint8_t>(n >> (24 - 8 * i));
      f.transport->publish(kCommandChannel, bomb.data(), static_cast<int>(bomb.size()));
      const uint8_t garbage[] = {1, 2, 3};
      f.transport->publish(kCommandChannel, garbage, 3);
      f.transport->publish(kCommandChannel, garbage, 1);
      bot_core::utime_t wrong_type;
      wrong_type.utime = utime;
      publish(*f.transport, kCommandChannel, wrong_type);
    }
    f.send(utime, 1.0);
  };
  const long before = scenarios::resident_memory_kb();
  for (tick = 0; tick < 3; ++tick) ASSERT_TRUE(link.tick(tick / 300.0, s.state, tau)) << link.message();
  EXPECT_LT(scenarios::resident_memory_kb() - before, 10000) << "kB more after a 24-byte datagram";
  EXPECT_EQ(link.rejected_commands(), 4);
  EXPECT_EQ(link.commands_applied(), 3);
  EXPECT_EQ(tau[6], 1.0);
}

// A well-formed forged command with 3000 N·m on every joint that beats the real controller
// to the simulator is applied — the link cannot tell it from a real one — but the plant's
// actuators saturate at the URDF's effort limits, and the saturated ticks are counted.
TEST(Protocol, AForgedCommandIsSaturatedAtTheEffortLimits) {
  Scene s;
  LcmTransport transport("memq://");
  FakeController fake(transport, s.m);
  fake.answer = [](int64_t utime, FakeController& f) {
    f.send(utime, 3000.0);  // the forger is faster
    f.send(utime, 1.0);     // the real controller: a duplicate now
  };
  SimulatorLink link(transport, s.m, fast_options());
  FunctionController<double> remote(
      [&](double t, MechanismState<double>& st, VecX<double>& tau) { ASSERT_TRUE(link.tick(t, st, tau)); });
  PeriodicController<double> at_300Hz(1.0 / 300.0, remote, s.m.nv());
  SaturatingController plant(at_300Hz, s.m);
  const VecX<double> limits = effort_limits(s.m);
  VecX<double> tau(s.m.nv());
  for (int k = 0; k < 5; ++k) {
    plant.tick(k / 300.0, s.state);
    tau.setZero();
    plant.compute(k / 300.0, s.state, tau);
    for (int i = 6; i < s.m.nv(); ++i) ASSERT_EQ(tau[i], limits[i]) << s.m.v_names()[i] << ", tick " << k;
  }
  EXPECT_EQ(tau[s.m.joint(s.m.find_joint("l_leg_kny")).v_index], 890.0);
  transport.drain();  // the real controller's last answer, still queued
  EXPECT_EQ(plant.saturated_ticks(), 5);
  EXPECT_EQ(link.duplicate_commands(), 5);
  EXPECT_DOUBLE_EQ(plant.max_effort_ratio(), 1.0);
  EXPECT_GT(plant.max_requested_effort_ratio(), 3.0);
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
  EXPECT_EQ(commands, 0);
  // Stop messages are typed and checked: before any good state, with a wrong payload, with a
  // utime far from the states', they are ignored and counted.
  bot_core::utime_t stop;
  stop.utime = 0;
  publish(transport, kStopChannel, stop);  // no good state yet
  node.spin_once(50);
  codec.init_state_message(msg);
  codec.to_message(1.0, s.state, VecX<double>::Zero(s.m.nv()), msg);  // utime 10⁶, good
  publish(transport, kStateChannel, msg);
  node.spin_once(50);
  transport.drain();  // deliver the node's command to the counter above
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(commands, 1);
  const uint8_t junk[] = {0xde, 0xad};
  transport.publish(kStopChannel, junk, 2);
  node.spin_once(50);
  stop.utime = 5000000;  // 4 s after the last state
  publish(transport, kStopChannel, stop);
  node.spin_once(50);
  stop.utime = 999999;  // before it
  publish(transport, kStopChannel, stop);
  node.spin_once(50);
  EXPECT_EQ(node.rejected_stops(), 4);
  stop.utime = 1000000 + 3333;  // the simulator's last tick
  publish(transport, kStopChannel, stop);
  EXPECT_EQ(node.run(), NodeExit::stop_message);
}

// The stop's window ("within 1 s after the last state") is computed without overflow: a state
// stamped near the largest utime, then a stop just after it, stops the node (last + 10⁶ would
// wrap around and reject it — undefined behaviour, found by the sanitizer pass).
TEST(Protocol, NodeStopWindowDoesNotOverflowNearTheLargestUtime) {
  Scene s;
  LcmTransport transport("memq://");
  MechanismState<double> node_state(s.m);
  ControllerNode node(transport, node_state, [](double, MechanismState<double>&, VecX<double>&) {});
  const BotCoreCodec codec(s.m);
  bot_core::robot_state_t msg;
  codec.init_state_message(msg);
  codec.to_message(0.0, s.state, VecX<double>::Zero(s.m.nv()), msg);
  msg.utime = std::numeric_limits<int64_t>::max() - 10;
  publish(transport, kStateChannel, msg);
  node.spin_once(50);
  ASSERT_EQ(node.rejected_states(), 0) << node.last_error();
  bot_core::utime_t stop;
  stop.utime = std::numeric_limits<int64_t>::max();
  publish(transport, kStopChannel, stop);
  EXPECT_EQ(node.run(), NodeExit::stop_message);
  EXPECT_EQ(node.rejected_stops(), 0);
}

// States that arrive while the law runs are not answered late one by one: the newest waiting
// one is answered and the others are counted; a state older than the last answered one is
// rejected; gaps in the tick sequence are counted as missing.
TEST(Protocol, NodeAnswersTheNewestStateAndCountsTheRest) {
  Scene s;
  LcmTransport transport("memq://");
  MechanismState<double> node_state(s.m);
  std::vector<double> answered;
  ControllerNode node(transport, node_state,
                      [&](double t, MechanismState<double>&, VecX<double>&) { answered.push_back(t); });
  const BotCoreCodec codec(s.m);
  bot_core::robot_state_t msg;
  codec.init_state_message(msg);
  for (int k : {0, 1, 2}) {
    codec.to_message(k / 300.0, s.state, VecX<double>::Zero(s.m.nv()), msg);
    publish(transport, kStateChannel, msg);
  }
  EXPECT_TRUE(node.spin_once(50));
  ASSERT_EQ(answered.size(), 1u);
  EXPECT_DOUBLE_EQ(answered[0], std::floor(2 / 300.0 * 1e6) * 1e-6);
  EXPECT_EQ(node.states_skipped(), 2);
  codec.to_message(1 / 300.0, s.state, VecX<double>::Zero(s.m.nv()), msg);  // older than the one answered
  publish(transport, kStateChannel, msg);
  node.spin_once(50);
  EXPECT_EQ(node.rejected_states(), 1);
  codec.to_message(7 / 300.0, s.state, VecX<double>::Zero(s.m.nv()), msg);  // ticks 3–6 never came
  publish(transport, kStateChannel, msg);
  node.spin_once(50);
  EXPECT_EQ(answered.size(), 2u);
  EXPECT_EQ(node.states_missing(), 4);
  EXPECT_EQ(node.states_received(), 5);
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
