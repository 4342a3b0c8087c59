#include "robodyn/lcm/sim_link.h"

#include <time.h>

#include <algorithm>
#include <bot_core/utime_t.hpp>
#include <cerrno>
#include <cmath>
#include <cstdio>

#include "robodyn/common/error.h"
#include "robodyn/lcm/bounded_decode.h"
#include "robodyn/lcm/channels.h"

namespace robodyn::lcm {

namespace {

double microseconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double, std::micro>(d).count();
}

// Sleeps until an absolute CLOCK_MONOTONIC time (steady_clock's clock on Linux), so the
// wake-ups do not drift with the time spent between them.
void sleep_until_absolute(std::chrono::steady_clock::time_point deadline) {
  const auto ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(deadline.time_since_epoch()).count();
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / 1000000000);
  ts.tv_nsec = static_cast<long>(ns % 1000000000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

}  // namespace

SimulatorLink::SimulatorLink(LcmTransport& transport, const Mechanism& mechanism,
                             const SimulatorLinkOptions& options)
    : transport_(&transport),
      codec_(mechanism),
      options_(options),
      applied_tau_(VecX<double>::Zero(mechanism.nv())) {
  if (!(options.period > 0) || !std::isfinite(options.period))
    throw Error("simulator link: the controller period must be > 0");
  if (!(options.timeout_ms > 0) || !std::isfinite(options.timeout_ms))
    throw Error("simulator link: the command timeout must be > 0 ms");
  if (!options.lock_step && !(options.realtime > 0 && options.realtime <= 100))
    throw Error("simulator link: the real-time factor must be in (0, 100]");
  if (!options.lock_step && (options.actuation_delay < 1 || options.actuation_delay > 4))
    throw Error("simulator link: the actuation delay must be 1 to 4 ticks (got " +
                std::to_string(options.actuation_delay) + ")");
  codec_.init_state_message(state_msg_);
  codec_.init_command_message(incoming_);
  codec_.init_command_message(held_);
  for (auto& slot : slots_) codec_.init_command_message(slot);
  slot_index_.fill(-1);
  buffer_.resize(static_cast<size_t>(state_msg_.getEncodedSize()));
  round_trips_.reserve(options.expected_ticks + 16);
  ages_.reserve(options.expected_ticks + 16);
  transport.subscribe(
      kCommandChannel, [this](const void* data, int size) { on_command(data, size); }, 16);
}

void SimulatorLink::log_event(const char* what, double t) {
  if (logged_ >= options_.max_logged_events) return;
  std::fprintf(stderr, "sim-server: t = %.4f s: %s%s\n", t, what,
               ++logged_ == options_.max_logged_events ? " (further events are only counted)" : "");
}

long SimulatorLink::published_index(int64_t utime) const {
  for (long n = newest_sent_; n >= 0 && n > newest_sent_ - kKept; --n)
    if (sent_utime_[n % kKept] == utime) return n;
  return -1;
}

void SimulatorLink::on_command(const void* data, int size) {
  const auto now = Clock::now();
  try {
    decode_bounded(data, size, codec_.num_joints(), incoming_);
  } catch (const std::exception& e) {
    ++rejected_;
    reject_reason_ = std::string("rejected a command: ") + e.what();
    log_event(reject_reason_.c_str(), now_t_);
    return;
  }
  const long j = published_index(incoming_.utime);
  if (j < 0) {
    if (newest_sent_ < 0 || incoming_.utime > sent_utime_[newest_sent_ % kKept]) {
      ++rejected_;
      reject_reason_ = "rejected a command: utime " + std::to_string(incoming_.utime) +
                       " answers no state sent (the last state sent has utime " +
                       (newest_sent_ < 0 ? std::string("none")
                                         : std::to_string(sent_utime_[newest_sent_ % kKept])) +
                       ")";
      log_event(reject_reason_.c_str(), now_t_);
    } else {
      ++stale_;
    }
    return;
  }
  const long max_age =
      options_.lock_step
          ? 0
          : static_cast<long>(std::ceil(options_.timeout_ms * 1e-3 / options_.period));
  if (answered_[j % kKept])
    ++duplicates_;
  else if (j < newest_accepted_)
    ++out_of_order_;
  else if (j < newest_sent_ - max_age)
    ++stale_;  // lock step: an answer to a tick given up on
  else
    accept(j, now);
}

bool SimulatorLink::accept(long j, Clock::time_point now) {
  try {
    codec_.check_command(incoming_);
  } catch (const Error& e) {
    ++rejected_;
    reject_reason_ = std::string("rejected a command (not applied): ") + e.what();
    log_event(reject_reason_.c_str(), now_t_);
    return false;
  }
  const int kept = static_cast<int>(j % kKept);
  answered_[kept] = true;
  slots_[j % kSlots] = incoming_;  // same sizes: no allocation
  slot_index_[j % kSlots] = j;
  newest_accepted_ = j;
  round_trips_.add(microseconds(now - sent_at_[kept]));
  if (overdue_[kept]) {
    const double next =
        static_cast<double>(j + options_.actuation_delay + 1) * options_.period / options_.realtime;
    if (now < wall_start_ +
                  std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(next)))
      ++late_;
  }
  last_good_ = now;
  missed_in_a_row_ = 0;
  have_command_ = true;
  if (lost_) {
    lost_ = false;
    if (regained_at_ < 0) regained_at_ = now_t_;
    log_event("a controller answers again; its commands take over from the local hold", now_t_);
  }
  return true;
}

void SimulatorLink::wait_until(Clock::time_point deadline) {
  // Receive while waiting (so arrival times are taken when the datagrams come), then sleep
  // the last stretch to the absolute deadline.
  while (true) {
    const double ms = std::chrono::duration<double, std::milli>(deadline - Clock::now()).count();
    if (ms <= 1.5) break;
    transport_->handle(static_cast<int>(ms - 1.0));
  }
  sleep_until_absolute(deadline);
  transport_->drain();
}

bool SimulatorLink::start_up(double t, int size) {
  // The controller process may still be starting: publish the first state until it answers.
  const auto first = Clock::now();
  const auto give_up = first + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(options_.startup_timeout_s));
  while (!answered_[0]) {
    sent_at_[0] = Clock::now();
    if (sent_at_[0] > give_up) break;
    transport_->publish(kStateChannel, buffer_.data(), size);
    const auto until = std::min(sent_at_[0] + std::chrono::milliseconds(50), give_up);
    for (auto now = Clock::now(); !answered_[0] && now < until; now = Clock::now())
      transport_->handle(static_cast<int>(
          std::ceil(std::chrono::duration<double, std::milli>(until - now).count())));
  }
  if (!answered_[0]) {
    message_ = "no command from the controller within " +
               std::to_string(options_.startup_timeout_s) + " s at " + transport_->url() +
               (reject_reason_.empty() ? "" : " (" + reject_reason_ + ")");
    return false;
  }
  wall_start_ = Clock::now();
  startup_s_ = std::chrono::duration<double>(wall_start_ - first).count();
  return true;
}

void SimulatorLink::count_due(long k, Clock::time_point now) {
  const long j = k - options_.actuation_delay;
  if (j < 0 || answered_[j % kKept]) return;
  ++misses_;
  overdue_[j % kKept] = true;
  if (!lost_)
    log_event("deadline miss: the command for the state of the previous tick has not arrived",
              now_t_);
}

void SimulatorLink::choose_command(long k) {
  const long target = (options_.lock_step || k == 0) ? k : k - options_.actuation_delay;
  int best = -1;
  for (int s = 0; s < kSlots; ++s)
    if (slot_index_[s] > in_use_ && slot_index_[s] <= target &&
        (best < 0 || slot_index_[s] > slot_index_[best]))
      best = s;
  if (best >= 0) {
    held_ = slots_[best];
    in_use_ = slot_index_[best];
    ++applied_;
  }
  if (in_use_ >= 0) ages_.add(static_cast<double>(k - in_use_));
}

void SimulatorLink::check_lost(double t, Clock::time_point now) {
  const bool gone =
      options_.lock_step
          ? missed_in_a_row_ > options_.max_missed_in_a_row
          : now - last_good_ > std::chrono::duration<double, std::milli>(options_.timeout_ms);
  if (lost_ || !gone) return;
  lost_ = true;
  ++losses_;
  if (lost_at_ < 0) lost_at_ = t;
  logged_ = 0;  // always say this one
  const std::string what =
      std::string("the controller is lost (no good command for ") +
      (options_.lock_step ? std::to_string(missed_in_a_row_) + " ticks"
                          : std::to_string(options_.timeout_ms) + " ms") +
      "); " + (options_.fallback ? "the local hold takes over" : "holding its last command");
  log_event(what.c_str(), t);
}

bool SimulatorLink::tick(double t, MechanismState<double>& state, VecX<double>& tau) {
  now_t_ = t;
  const long k = ticks_;
  if (k > 0 && !options_.lock_step) {
    const double at = static_cast<double>(k) * options_.period / options_.realtime;
    const auto deadline = wall_start_ + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(at));
    if (Clock::now() > deadline + std::chrono::duration<double>(options_.period)) ++sim_late_;
    wait_until(deadline);
    count_due(k, Clock::now());
  }
  const int kept = static_cast<int>(k % kKept);
  codec_.to_message(t, state, applied_tau_, state_msg_);
  const int size = state_msg_.encode(buffer_.data(), 0, static_cast<int>(buffer_.size()));
  if (size < 0) throw Error("robot_state_t: encoding failed");
  sent_utime_[kept] = state_msg_.utime;
  answered_[kept] = overdue_[kept] = false;
  newest_sent_ = k;
  if (k == 0) {
    if (!start_up(t, size)) return false;
  } else {
    sent_at_[kept] = Clock::now();
    transport_->publish(kStateChannel, buffer_.data(), size);
    if (options_.lock_step) {
      const double wait_ms = lost_ ? std::min(options_.timeout_ms, 2.0) : options_.timeout_ms;
      const auto until = sent_at_[kept] + std::chrono::duration_cast<Clock::duration>(
                                              std::chrono::duration<double, std::milli>(wait_ms));
      for (auto now = Clock::now(); !answered_[kept] && now < until; now = Clock::now())
        transport_->handle(static_cast<int>(
            std::ceil(std::chrono::duration<double, std::milli>(until - now).count())));
      if (!answered_[kept]) {
        ++misses_;
        ++missed_in_a_row_;
        if (!lost_) log_event("no command in time; holding the last one", t);
      }
    }
  }
  choose_command(k);
  check_lost(t, Clock::now());
  if (lost_) ++lost_ticks_;
  if (lost_ && options_.fallback) {
    tau.setZero();
    options_.fallback(t, state, tau);
  } else {
    codec_.apply_command(held_, state, applied_tau_, options_.period, tau);
  }
  applied_tau_ = tau;
  ++ticks_;
  return true;
}

void SimulatorLink::send_stop() {
  bot_core::utime_t stop;
  stop.utime = newest_sent_ >= 0 ? sent_utime_[newest_sent_ % kKept] : 0;
  std::vector<uint8_t> bytes(static_cast<size_t>(stop.getEncodedSize()));
  stop.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  transport_->publish(kStopChannel, bytes.data(), static_cast<int>(bytes.size()));
}

}  // namespace robodyn::lcm
