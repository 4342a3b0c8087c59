// Broad phase: sweep-and-prune on one axis (Baraff, "Dynamic simulation of non-penetrating
// rigid bodies", PhD thesis, Cornell 1992, §6.2; Cohen et al., I-COLLIDE, 1995). The interval
// ends of the boxes' projections stay sorted between calls, so insertion sort costs about
// O(n) when the bodies moved little since the previous call (temporal coherence); the sweep
// reports every pair whose boxes overlap on all three axes. No allocation after reset().
#pragma once

#include <algorithm>
#include <vector>

#include "robodyn/spatial/types.h"

namespace robodyn {

struct Aabb {
  Vec3<double> lo = Vec3<double>::Zero(), hi = Vec3<double>::Zero();
  bool overlaps(const Aabb& o) const { return (lo.array() <= o.hi.array()).all() && (o.lo.array() <= hi.array()).all(); }
};

class SweepAndPrune {
 public:
  /// Prepares for n boxes (allocates).
  void reset(int n) {
    ends_.clear();
    for (int i = 0; i < n; ++i) {
      ends_.push_back({0.0, i, true});
      ends_.push_back({0.0, i, false});
    }
    active_.assign(n, 0);
    active_.clear();
    active_.reserve(n);
  }

  /// Calls f(i, j), i < j, for every pair of boxes[0 .. n) that overlap (n as in reset()).
  template <typename F>
  void overlapping_pairs(const std::vector<Aabb>& boxes, F&& f) {
    for (End& e : ends_) e.value = e.is_min ? boxes[e.box].lo.x() : boxes[e.box].hi.x();
    // Insertion sort: nearly sorted input from the previous call. Minima sort before maxima at
    // equal values so that touching intervals count as overlapping.
    for (std::size_t i = 1; i < ends_.size(); ++i) {
      const End e = ends_[i];
      std::size_t j = i;
      for (; j > 0 && before(e, ends_[j - 1]); --j) ends_[j] = ends_[j - 1];
      ends_[j] = e;
    }
    active_.clear();
    for (const End& e : ends_) {
      if (!e.is_min) {
        // Always found for finite boxes; a NaN box (a diverging state) may sort out of order.
        const auto it = std::find(active_.begin(), active_.end(), e.box);
        if (it != active_.end()) active_.erase(it);
        continue;
      }
      for (int other : active_)
        if (boxes[other].overlaps(boxes[e.box])) f(std::min(other, e.box), std::max(other, e.box));
      active_.push_back(e.box);
    }
  }

 private:
  struct End {
    double value;
    int box;
    bool is_min;
  };
  static bool before(const End& a, const End& b) {
    return a.value < b.value || (a.value == b.value && a.is_min && !b.is_min);
  }
  std::vector<End> ends_;
  std::vector<int> active_;
};

}  // namespace robodyn
