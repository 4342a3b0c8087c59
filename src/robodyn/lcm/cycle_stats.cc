#include "robodyn/lcm/cycle_stats.h"

#include <algorithm>
#include <cmath>

namespace robodyn::lcm {

CycleSummary CycleStats::summary(double deadline_us) const {
  CycleSummary s;
  s.count = count();
  if (samples_.empty()) return s;
  std::vector<double> sorted = samples_;
  std::sort(sorted.begin(), sorted.end());
  const auto rank = [&](double p) {
    const long k = static_cast<long>(std::ceil(p * static_cast<double>(sorted.size()))) - 1;
    return sorted[static_cast<size_t>(std::clamp(k, 0L, s.count - 1))];
  };
  s.min_us = sorted.front();
  s.max_us = sorted.back();
  s.median_us = rank(0.5);
  s.p99_us = rank(0.99);
  if (deadline_us > 0)
    s.deadline_misses = static_cast<long>(sorted.end() - std::upper_bound(sorted.begin(), sorted.end(), deadline_us));
  return s;
}

}  // namespace robodyn::lcm
