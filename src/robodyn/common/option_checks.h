// Checks for numeric command-line and API options that plain range checks get wrong: NaN
// passes every `x <= 0` test, 1e-300 is positive, and a rate of 1e9 Hz is a valid double.
// Each check returns an empty string when the value is acceptable, else one line saying what
// is wrong and what was expected (the caller adds the option's name).
#pragma once

#include <string>

namespace robodyn {

/// Limits that keep a run finite in time and memory; documented in docs/cli.md.
struct OptionLimits {
  static constexpr double max_rate_hz = 1e5;        ///< controller and sampling rates
  static constexpr double max_steps = 1e9;          ///< integrator steps (or ticks) of one run
  static constexpr double min_realtime = 1e-3;      ///< slowest pacing (1000 s of wall per s)
  static constexpr double max_realtime = 1e3;       ///< fastest paced run (0 means unpaced)
  static constexpr double max_duration_s = 1e7;     ///< simulated time of one run (~116 days)
};

/// `text` is a finite number when it parses as one ("nan", "inf", "1e999" do not).
std::string check_finite_number(const std::string& text);

/// lo ≤ x ≤ hi (or lo < x when `open_below`), x finite.
std::string check_in_range(double x, double lo, double hi, bool open_below = false, const std::string& unit = "");

/// A rate in Hz: 0 < r ≤ max_rate_hz (or 0 itself when `zero_means_off`).
std::string check_rate(double hz, bool zero_means_off);

/// A real-time pacing factor: 0 (as fast as possible) or within [min_realtime, max_realtime].
std::string check_realtime_factor(double factor);

/// A TCP port: 0..65535, or −1 when `minus_one_means_default`.
std::string check_port(long port, bool minus_one_means_default);

/// The number of fixed steps `duration / step` stays within max_steps; the message says how
/// many steps the request would take ("--dt 1e-300 s would take 1e+300 steps …").
std::string check_step_count(const std::string& step_option, double step_s, double duration_s);

}  // namespace robodyn
