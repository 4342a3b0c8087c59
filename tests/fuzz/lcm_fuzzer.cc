// libFuzzer target for the LCM datagrams the simulator and the balance controller receive
// (lcm/bounded_decode.h, then lcm/conversions.h as sim_link.cc and controller_node.cc use them)
// on a floating two-link arm (fuzz_arm.h). The first byte picks the channel's type —
// robot_state_t, atlas_command_t or the utime_t of a stop — and the rest is the datagram. Any
// input either decodes into a message the codec accepts, leaving a finite state with a unit
// quaternion (a state) or a torque of the model's size that is zero on the floating base (a
// command), or throws robodyn::Error with a one-line message — no crash, no sanitizer report, no
// allocation beyond the datagram's own size. Built and run by tools/fuzz; seeds in
// tests/fuzz/corpus/lcm/.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fuzz_arm.h"
#include "robodyn/common/error.h"
#include "robodyn/dynamics/mechanism_state.h"
#include "robodyn/lcm/bounded_decode.h"
#include "robodyn/lcm/conversions.h"

namespace {

namespace lcm = robodyn::lcm;

void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "lcm_fuzzer: %s\n", what);
    std::abort();
  }
}

const lcm::BotCoreCodec& codec() {
  static const lcm::BotCoreCodec c(robodyn::fuzz::floating_arm());
  return c;
}

// A state the codec accepted must survive being sent back: encode, then the bounded decode.
void state(const void* data, int size) {
  bot_core::robot_state_t msg;
  lcm::decode_bounded(data, size, codec().num_joints(), msg);
  robodyn::MechanismState<double> s(codec().mechanism());
  codec().from_message(msg, s);
  require(s.q().allFinite() && s.v().allFinite(), "a non-finite state was accepted");
  require(std::abs(s.q().head<4>().norm() - 1.0) < 1e-9, "the base quaternion is not normalised");
  std::vector<std::uint8_t> again(static_cast<size_t>(msg.getEncodedSize()));
  require(msg.encode(again.data(), 0, static_cast<int>(again.size())) == static_cast<int>(again.size()),
          "an accepted state does not re-encode");
  bot_core::robot_state_t back;
  lcm::decode_bounded(again.data(), static_cast<int>(again.size()), codec().num_joints(), back);
}

void command(const void* data, int size) {
  bot_core::atlas_command_t msg;
  lcm::decode_bounded(data, size, codec().num_joints(), msg);
  codec().check_command(msg);
  robodyn::MechanismState<double> s(codec().mechanism());
  const int nv = codec().mechanism().nv();
  const robodyn::VecX<double> measured = robodyn::VecX<double>::Zero(nv);
  robodyn::VecX<double> tau(nv);
  codec().apply_command(msg, s, measured, 1e-3, tau);
  require(tau.size() == nv && tau.head<6>().isZero(0.0), "a command moved the floating base");
}

void stop(const void* data, int size) {
  bot_core::utime_t msg;
  lcm::decode_bounded(data, size, msg);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // One byte over the limit still reaches its check; longer inputs teach the fuzzer nothing.
  if (size == 0 || size - 1 > static_cast<size_t>(lcm::kMaxMessageBytes) + 1) return 0;
  const void* datagram = data + 1;
  const int bytes = static_cast<int>(size - 1);
  try {
    switch (data[0] % 3) {
      case 0: state(datagram, bytes); break;
      case 1: command(datagram, bytes); break;
      default: stop(datagram, bytes); break;
    }
  } catch (const robodyn::Error& error) {
    require(std::string(error.what()).find('\n') == std::string::npos, "a multi-line error message");
  }
  return 0;
}
