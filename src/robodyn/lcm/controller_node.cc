#include "robodyn/lcm/controller_node.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "robodyn/common/error.h"
#include "robodyn/lcm/channels.h"

namespace robodyn::lcm {

using Clock = std::chrono::steady_clock;

const char* node_exit_name(NodeExit exit) {
  switch (exit) {
    case NodeExit::stop_message: return "stop message";
    case NodeExit::stop_requested: return "signal";
    case NodeExit::idle_timeout: return "idle timeout";
    case NodeExit::no_state: return "no state received";
  }
  return "?";
}

ControllerNode::ControllerNode(LcmTransport& transport, MechanismState<double>& state, ControlLaw law,
                               const ControllerNodeOptions& options)
    : transport_(&transport),
      state_(&state),
      law_(std::move(law)),
      options_(options),
      codec_(state.mechanism()),
      tau_(VecX<double>::Zero(state.nv())) {
  codec_.init_state_message(incoming_);
  codec_.init_command_message(command_);
  buffer_.resize(static_cast<size_t>(command_.getEncodedSize()));
  compute_.reserve(options.expected_states + 16);
  transport.subscribe(kStateChannel, [this](const void* data, int size) { on_state(data, size); }, 2);
  transport.subscribe(kStopChannel, [this](const void*, int) { stop_ = true; }, 1);
}

void ControllerNode::on_state(const void* data, int size) {
  const auto start = Clock::now();
  ++received_;
  double t = 0;
  try {
    if (incoming_.decode(data, 0, size) < 0) throw Error("robot_state_t: cannot decode the message");
    t = codec_.from_message(incoming_, *state_);
  } catch (const std::exception& e) {
    if (rejected_++ < 5) std::fprintf(stderr, "balance-controller: rejected a state: %s\n", e.what());
    last_error_ = e.what();
    return;
  }
  tau_.setZero();
  law_(t, *state_, tau_);
  if (!tau_.allFinite()) {
    if (bad_torques_++ < 5) std::fprintf(stderr, "balance-controller: t = %.4f s: non-finite torque, not sent\n", t);
    last_error_ = "the controller produced a non-finite torque";
    return;
  }
  codec_.torque_command(incoming_.utime, tau_, command_);
  const int n = command_.encode(buffer_.data(), 0, static_cast<int>(buffer_.size()));
  if (n < 0) throw Error("atlas_command_t: encoding failed");
  transport_->publish(kCommandChannel, buffer_.data(), n);
  ++sent_;
  compute_.add(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
}

bool ControllerNode::spin_once(int timeout_ms) { return transport_->handle(timeout_ms); }

NodeExit ControllerNode::run(const volatile std::sig_atomic_t* stop_requested) {
  auto last = Clock::now();
  while (true) {
    if (stop_) return NodeExit::stop_message;
    if (stop_requested && *stop_requested) return NodeExit::stop_requested;
    if (transport_->handle(100)) {
      last = Clock::now();
      continue;
    }
    const double idle = std::chrono::duration<double>(Clock::now() - last).count();
    if (received_ == 0 && idle > options_.startup_timeout_s) return NodeExit::no_state;
    if (received_ > 0 && idle > options_.idle_timeout_s) return NodeExit::idle_timeout;
  }
}

}  // namespace robodyn::lcm
