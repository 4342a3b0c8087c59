// Counts heap allocations (malloc family and operator new) made by the current thread
// while a counter is alive. Used to assert zero allocation in hot paths (docs/design.md#performance).
//
//   robodyn::testing::AllocationCounter counter;
//   mass_matrix(state, M);
//   EXPECT_EQ(counter.count(), 0);
#pragma once

#include <cstddef>

namespace robodyn::testing {

class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;

  /// Allocations made by this thread since construction.
  std::size_t count() const;

 private:
  std::size_t start_;
  bool was_active_;
};

}  // namespace robodyn::testing
