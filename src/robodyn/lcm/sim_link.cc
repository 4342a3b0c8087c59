#include "robodyn/lcm/sim_link.h"

#include <bot_core/utime_t.hpp>
#include <cmath>
#include <cstdio>

#include "robodyn/common/error.h"
#include "robodyn/lcm/channels.h"

namespace robodyn::lcm {

using Clock = std::chrono::steady_clock;

SimulatorLink::SimulatorLink(LcmTransport& transport, const Mechanism& mechanism, const SimulatorLinkOptions& options)
    : transport_(&transport), codec_(mechanism), options_(options), applied_tau_(VecX<double>::Zero(mechanism.nv())) {
  if (!(options.period > 0)) throw Error("simulator link: the controller period must be > 0");
  if (!(options.timeout_ms > 0)) throw Error("simulator link: the command timeout must be > 0 ms");
  codec_.init_state_message(state_msg_);
  codec_.init_command_message(incoming_);
  codec_.init_command_message(held_);
  buffer_.resize(static_cast<size_t>(state_msg_.getEncodedSize()));
  cycles_.reserve(options.expected_ticks + 16);
  transport.subscribe(kCommandChannel, [this](const void* data, int size) { on_command(data, size); });
}

void SimulatorLink::log_event(const char* what, double t) {
  if (logged_ >= options_.max_logged_events) return;
  std::fprintf(stderr, "sim-server: t = %.4f s: %s%s\n", t, what,
               ++logged_ == options_.max_logged_events ? " (further events are only counted)" : "");
}

void SimulatorLink::on_command(const void* data, int size) {
  try {
    if (incoming_.decode(data, 0, size) < 0) throw Error("atlas_command_t: cannot decode the message");
  } catch (const std::exception& e) {  // e.g. a negative joint count makes the generated decode throw
    ++rejected_;
    reject_reason_ = std::string("rejected a command: ") + e.what();
    log_event(reject_reason_.c_str(), expected_utime_ * 1e-6);
    return;
  }
  if (incoming_.utime < expected_utime_) {  // answer to a tick we already gave up on
    ++stale_;
    return;
  }
  if (received_) return;  // a duplicate for this tick
  try {
    if (incoming_.utime != expected_utime_)
      throw Error("atlas_command_t: utime " + std::to_string(incoming_.utime) + " is ahead of the state sent (" +
                  std::to_string(expected_utime_) + ")");
    codec_.check_command(incoming_);
  } catch (const Error& e) {
    ++rejected_;
    reject_reason_ = std::string("rejected a command (not applied): ") + e.what();
    log_event(reject_reason_.c_str(), expected_utime_ * 1e-6);
    return;
  }
  received_ = true;
  received_at_ = Clock::now();
}

bool SimulatorLink::wait_for_command(Clock::time_point until) {
  while (!received_) {
    const auto now = Clock::now();
    if (now >= until) break;
    const double ms = std::chrono::duration<double, std::milli>(until - now).count();
    transport_->handle(static_cast<int>(std::ceil(ms)));
  }
  return received_;
}

bool SimulatorLink::tick(double t, MechanismState<double>& state, VecX<double>& tau) {
  expected_utime_ = utime_from_seconds(t);
  codec_.to_message(t, state, applied_tau_, state_msg_);
  const int size = state_msg_.encode(buffer_.data(), 0, static_cast<int>(buffer_.size()));
  if (size < 0) throw Error("robot_state_t: encoding failed");
  received_ = false;
  auto sent = Clock::now();
  transport_->publish(kStateChannel, buffer_.data(), size);
  if (ticks_ == 0) {  // the controller may still be starting: ask again until it answers
    const auto give_up = sent + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(options_.startup_timeout_s));
    while (!wait_for_command(std::min(sent + std::chrono::milliseconds(50), give_up)) && Clock::now() < give_up) {
      sent = Clock::now();
      transport_->publish(kStateChannel, buffer_.data(), size);
    }
  } else {
    wait_for_command(sent + std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double, std::milli>(options_.timeout_ms)));
  }
  ++ticks_;
  if (received_) {
    if (ticks_ > 1) cycles_.add(std::chrono::duration<double, std::micro>(received_at_ - sent).count());
    held_ = incoming_;  // same sizes: no allocation
    have_command_ = true;
    missed_in_a_row_ = 0;
    ++applied_;
  } else {
    ++late_;
    ++missed_in_a_row_;
    log_event(have_command_ ? "no command in time; holding the last one" : "no command yet", t);
    if (!have_command_) {
      message_ = "no command from the controller within " + std::to_string(options_.startup_timeout_s) +
                 " s at " + transport_->url() + (reject_reason_.empty() ? "" : " (" + reject_reason_ + ")");
      return false;
    }
    if (missed_in_a_row_ > options_.max_missed_in_a_row) {
      message_ = "the controller stopped answering: " + std::to_string(missed_in_a_row_) +
                 " ticks in a row without a command at " + transport_->url();
      return false;
    }
  }
  codec_.apply_command(held_, state, applied_tau_, options_.period, tau);
  applied_tau_ = tau;
  return true;
}

void SimulatorLink::send_stop() {
  bot_core::utime_t stop;
  stop.utime = expected_utime_;
  std::vector<uint8_t> bytes(static_cast<size_t>(stop.getEncodedSize()));
  stop.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  transport_->publish(kStopChannel, bytes.data(), static_cast<int>(bytes.size()));
}

}  // namespace robodyn::lcm
