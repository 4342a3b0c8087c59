#include "robodyn/lcm/controller_node.h"

#include <algorithm>
#include <bot_core/utime_t.hpp>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "robodyn/common/error.h"
#include "robodyn/common/interrupt.h"
#include "robodyn/lcm/bounded_decode.h"
#include "robodyn/lcm/channels.h"

namespace robodyn::lcm {

const char* node_exit_name(NodeExit exit) {
  switch (exit) {
    case NodeExit::stop_message:
      return "stop message";
    case NodeExit::stop_requested:
      return "signal";
    case NodeExit::idle_timeout:
      return "idle timeout";
    case NodeExit::no_state:
      return "no state received";
  }
  return "?";
}

ControllerNode::ControllerNode(LcmTransport& transport, MechanismState<double>& state,
                               ControlLaw law, const ControllerNodeOptions& options)
    : transport_(&transport),
      state_(&state),
      law_(std::move(law)),
      options_(options),
      codec_(state.mechanism()),
      tau_(VecX<double>::Zero(state.nv())) {
  if (!(options.period > 0)) throw Error("controller node: the period must be > 0 s");
  if (!(options.publish_delay_s >= 0 && options.publish_delay_s < 1))
    throw Error("controller node: the publish delay must be in [0, 1) s");
  codec_.init_state_message(incoming_);
  codec_.init_command_message(command_);
  buffer_.resize(static_cast<size_t>(command_.getEncodedSize()));
  pending_.resize(static_cast<size_t>(incoming_.getEncodedSize()));
  // Enough delayed commands in flight for the delay at the tick rate (tests only).
  delayed_.resize(static_cast<size_t>(std::ceil(options.publish_delay_s / options.period)) + 4);
  for (Delayed& d : delayed_) d.bytes.resize(buffer_.size());
  compute_.reserve(options.expected_states + 16);
  transport.subscribe(
      kStateChannel, [this](const void* data, int size) { on_state(data, size); }, 16);
  transport.subscribe(
      kStopChannel, [this](const void* data, int size) { on_stop(data, size); }, 4);
}

void ControllerNode::on_state(const void* data, int size) {
  ++received_;
  if (size <= 0 || size > static_cast<int>(pending_.size())) {  // ours are all exactly this long
    if (rejected_++ < 5)
      std::fprintf(stderr, "balance-controller: rejected a state: %d bytes; expected %zu\n", size,
                   pending_.size());
    last_error_ = "a state of the wrong size";
    return;
  }
  if (pending_size_ > 0) ++skipped_;  // a newer state arrived before the older one was answered
  std::memcpy(pending_.data(), data, static_cast<size_t>(size));
  pending_size_ = size;
  pending_at_ = Clock::now();
  if (!batching_) answer_pending();  // dispatched by someone else's handle() (one thread, memq://)
}

void ControllerNode::on_stop(const void* data, int size) {
  bot_core::utime_t stop;
  std::string why;
  try {
    decode_bounded(data, size, stop);
    if (last_utime_ < 0)
      why = "no state has been received yet";
    else if (stop.utime < last_utime_ || stop.utime - last_utime_ > 1000000)  // both ≥ 0: no overflow
      why = "utime " + std::to_string(stop.utime) + " is not within 1 s after the last state's (" +
            std::to_string(last_utime_) + ")";
  } catch (const Error& e) {
    why = e.what();
  }
  if (why.empty()) {
    stop_ = true;
    return;
  }
  if (rejected_stops_++ < 5)
    std::fprintf(stderr, "balance-controller: ignored a stop message: %s\n", why.c_str());
}

void ControllerNode::answer_pending() {
  if (pending_size_ == 0) return;
  const auto start = pending_at_;
  const int size = pending_size_;
  pending_size_ = 0;
  double t = 0;
  try {
    decode_bounded(pending_.data(), size, codec_.num_joints(), incoming_);
    if (last_utime_ >= 0 && incoming_.utime <= last_utime_)
      throw Error("robot_state_t: utime " + std::to_string(incoming_.utime) +
                  " is not after the last one (" + std::to_string(last_utime_) + ")");
    t = codec_.from_message(incoming_, *state_);
  } catch (const std::exception& e) {
    if (rejected_++ < 5)
      std::fprintf(stderr, "balance-controller: rejected a state: %s\n", e.what());
    last_error_ = e.what();
    return;
  }
  if (last_utime_ >= 0) {
    const long ticks =
        std::lround(static_cast<double>(incoming_.utime - last_utime_) * 1e-6 / options_.period);
    if (ticks > 1) missing_ += ticks - 1;
  }
  last_utime_ = incoming_.utime;
  tau_.setZero();
  law_(t, *state_, tau_);
  if (!tau_.allFinite()) {
    if (bad_torques_++ < 5)
      std::fprintf(stderr, "balance-controller: t = %.4f s: non-finite torque, not sent\n", t);
    last_error_ = "the controller produced a non-finite torque";
    return;
  }
  codec_.torque_command(incoming_.utime, tau_, command_);
  const int n = command_.encode(buffer_.data(), 0, static_cast<int>(buffer_.size()));
  if (n < 0) throw Error("atlas_command_t: encoding failed");
  if (options_.publish_delay_s > 0 && delayed_count_ < static_cast<int>(delayed_.size())) {
    Delayed& d = delayed_[(delayed_head_ + delayed_count_++) % delayed_.size()];
    d.due = start + std::chrono::duration_cast<Clock::duration>(
                        std::chrono::duration<double>(options_.publish_delay_s));
    std::memcpy(d.bytes.data(), buffer_.data(), static_cast<size_t>(n));
    d.size = n;
    compute_.add(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
    return;
  }
  transport_->publish(kCommandChannel, buffer_.data(), n);
  ++sent_;
  compute_.add(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
}

void ControllerNode::publish_due(Clock::time_point now) {
  while (delayed_count_ > 0 && delayed_[delayed_head_].due <= now) {
    const Delayed& d = delayed_[delayed_head_];
    transport_->publish(kCommandChannel, d.bytes.data(), d.size);
    ++sent_;
    delayed_head_ = (delayed_head_ + 1) % static_cast<int>(delayed_.size());
    --delayed_count_;
  }
}

int ControllerNode::wait_ms(int limit) const {
  if (delayed_count_ == 0) return limit;
  const double ms =
      std::chrono::duration<double, std::milli>(delayed_[delayed_head_].due - Clock::now()).count();
  return std::max(0, std::min(limit, static_cast<int>(std::ceil(ms))));
}

bool ControllerNode::spin_once(int timeout_ms) {
  batching_ = true;
  const bool got = transport_->handle(wait_ms(timeout_ms));
  if (got) transport_->drain();  // everything waiting: only the newest state is answered
  batching_ = false;
  answer_pending();
  publish_due(Clock::now());
  return got;
}

NodeExit ControllerNode::run(const volatile std::sig_atomic_t* stop_requested) {
  auto last = Clock::now();
  while (true) {
    if (stop_) return NodeExit::stop_message;
    // The flag of a caller, or SIGINT/SIGTERM through the process-wide request the robodyn
    // command line installs (common/interrupt.h), so the command exits 130/143 like the others.
    if ((stop_requested && *stop_requested) || interrupt_requested()) return NodeExit::stop_requested;
    if (spin_once(100)) {
      last = Clock::now();
      continue;
    }
    const double idle = std::chrono::duration<double>(Clock::now() - last).count();
    if (received_ == 0 && idle > options_.startup_timeout_s) return NodeExit::no_state;
    if (received_ > 0 && idle > options_.idle_timeout_s) return NodeExit::idle_timeout;
  }
}

}  // namespace robodyn::lcm
