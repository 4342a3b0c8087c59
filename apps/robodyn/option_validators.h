// CLI11 validators over robodyn/common/option_checks.h, shared by every command so that no
// numeric option accepts NaN, infinities or values that would make a run endless.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "robodyn/common/option_checks.h"

namespace robodyn::cli {

/// Wraps a check on the parsed double (empty string = fine).
template <typename Check>
CLI::Validator number_validator(std::string description, Check check) {
  return CLI::Validator(
      [check](std::string& text) -> std::string {
        if (text.empty()) return "";  // a flag-style use of an option with an optional value
        std::string error = check_finite_number(text);
        if (!error.empty()) return error;
        double x = 0.0;
        if (!CLI::detail::lexical_cast(text, x)) return "'" + text + "' is not a number";
        return check(x);
      },
      std::move(description));
}

/// lo ≤ x ≤ hi (finite).
inline CLI::Validator finite_range(double lo, double hi, std::string unit = "") {
  return number_validator("[" + std::to_string(lo) + ", " + std::to_string(hi) + "]",
                          [=](double x) { return check_in_range(x, lo, hi, false, unit); });
}

/// 0 < x ≤ hi (finite).
inline CLI::Validator positive_up_to(double hi, std::string unit = "") {
  return number_validator("POSITIVE", [=](double x) { return check_in_range(x, 0.0, hi, true, unit); });
}

/// Simulated durations: 0 ≤ t ≤ OptionLimits::max_duration_s.
inline CLI::Validator duration_seconds() { return finite_range(0.0, OptionLimits::max_duration_s, "s"); }

/// Controller / sampling rates in Hz (0 allowed when it means "off").
inline CLI::Validator rate_hz(bool zero_means_off) {
  return number_validator("RATE", [=](double x) { return check_rate(x, zero_means_off); });
}

/// Real-time pacing factors: 0 or [1e-3, 1e3].
inline CLI::Validator realtime_factor() {
  return number_validator("FACTOR", [](double x) { return check_realtime_factor(x); });
}

/// TCP ports (-1 = the command's default when allowed).
inline CLI::Validator tcp_port(bool minus_one_means_default) {
  return number_validator("PORT", [=](double x) {
    if (x != static_cast<double>(static_cast<long>(x))) return std::string("expected a whole port number");
    return check_port(static_cast<long>(x), minus_one_means_default);
  });
}

/// Adds a "finite if numeric" check to every option of `app` and its subcommands, so a NaN
/// or infinity is refused even by an option whose own check forgets it.
void forbid_non_finite_numbers(CLI::App& app);

/// Throws a usage error (exit 2) when `duration / step` exceeds OptionLimits::max_steps.
void require_step_budget(const std::string& step_option, double step_s, double duration_s);

}  // namespace robodyn::cli
