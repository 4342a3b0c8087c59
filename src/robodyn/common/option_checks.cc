// Numeric option checks (option_checks.h).
#include "robodyn/common/option_checks.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace robodyn {

namespace {
std::string format(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}
}  // namespace

std::string check_finite_number(const std::string& text) {
  if (text.empty()) return "";
  errno = 0;
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') return "";  // not a number at all: other checks decide
  if (!std::isfinite(x) || (errno == ERANGE && std::abs(x) > 1.0))
    return "'" + text + "' is not a finite number";
  return "";
}

std::string check_in_range(double x, double lo, double hi, bool open_below, const std::string& unit) {
  const std::string u = unit.empty() ? "" : " " + unit;
  if (!std::isfinite(x)) return format(x) + u + " is not a finite number";
  const bool below = open_below ? !(x > lo) : !(x >= lo);
  if (below || !(x <= hi))
    return format(x) + u + " is out of range; expected " + (open_below ? "(" : "[") + format(lo) + ", " +
           format(hi) + "]" + u;
  return "";
}

std::string check_rate(double hz, bool zero_means_off) {
  if (zero_means_off && hz == 0.0) return "";
  if (!std::isfinite(hz)) return format(hz) + " Hz is not a finite rate";
  if (!(hz > 0.0) || !(hz <= OptionLimits::max_rate_hz))
    return format(hz) + " Hz is out of range; expected " + (zero_means_off ? "0 (off) or " : "") + "0 < rate ≤ " +
           format(OptionLimits::max_rate_hz) + " Hz";
  return "";
}

std::string check_realtime_factor(double factor) {
  if (factor == 0.0) return "";
  if (!std::isfinite(factor) || !(factor >= OptionLimits::min_realtime) || !(factor <= OptionLimits::max_realtime))
    return format(factor) + " is not a pacing factor; expected 0 (as fast as possible) or " +
           format(OptionLimits::min_realtime) + " ≤ factor ≤ " + format(OptionLimits::max_realtime) +
           " (1 = real time)";
  return "";
}

std::string check_port(long port, bool minus_one_means_default) {
  if (minus_one_means_default && port == -1) return "";
  if (port < 0 || port > 65535)
    return std::to_string(port) + " is not a port; expected 0 (any free port)" +
           (minus_one_means_default ? std::string(", -1 (the default)") : std::string()) + " or 1..65535";
  return "";
}

std::string check_step_count(const std::string& step_option, double step_s, double duration_s) {
  if (!std::isfinite(step_s) || !(step_s > 0.0)) return step_option + " " + format(step_s) + " s is not a positive step";
  const double steps = duration_s / step_s;
  if (steps > OptionLimits::max_steps)
    return step_option + " " + format(step_s) + " s would take " + format(steps) + " steps for " + format(duration_s) +
           " s (limit " + format(OptionLimits::max_steps) + "); use a larger step or a shorter duration";
  return "";
}

}  // namespace robodyn
