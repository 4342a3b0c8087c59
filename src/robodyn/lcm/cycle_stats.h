// Control-cycle statistics: every sample [µs] is kept (the vector is reserved up front and
// its pages touched, so adding neither allocates in the control loop nor grows the resident
// memory of a long run); the summary sorts a copy at the end.
#pragma once

#include <cstddef>
#include <vector>

namespace robodyn::lcm {

struct CycleSummary {
  long count = 0;
  double min_us = 0, median_us = 0, p99_us = 0, max_us = 0;
  long deadline_misses = 0;  ///< samples above the deadline
};

class CycleStats {
 public:
  /// Room for n samples, written once now so the pages are resident from the start.
  void reserve(long n) {
    samples_.assign(static_cast<std::size_t>(n > 0 ? n : 0), 0.0);
    samples_.clear();
  }
  void add(double us) { samples_.push_back(us); }
  long count() const { return static_cast<long>(samples_.size()); }
  const std::vector<double>& samples() const { return samples_; }
  /// Nearest-rank percentiles; deadline_us ≤ 0 counts no misses.
  CycleSummary summary(double deadline_us) const;

 private:
  std::vector<double> samples_;
};

}  // namespace robodyn::lcm
