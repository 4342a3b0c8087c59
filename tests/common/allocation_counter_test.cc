// The allocation counter must see every kind of heap allocation, or the zero-allocation
// tests elsewhere would pass vacuously.
#include "allocation_counter.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

using robodyn::testing::AllocationCounter;

TEST(AllocationCounter, CountsOperatorNew) {
  AllocationCounter counter;
  auto p = std::make_unique<std::vector<double>>(100);
  EXPECT_GE(counter.count(), 2u);  // the vector object and its buffer
}

TEST(AllocationCounter, CountsEigenDynamicMatrices) {
  AllocationCounter counter;
  Eigen::MatrixXd m = Eigen::MatrixXd::Random(7, 9);
  EXPECT_GE(counter.count(), 1u);
  EXPECT_NE(m(0, 0), 2.0);
}

TEST(AllocationCounter, CountsLongStrings) {
  AllocationCounter counter;
  std::string s(200, 'x');
  EXPECT_EQ(counter.count(), 1u);
}

TEST(AllocationCounter, FixedSizeEigenDoesNotAllocate) {
  AllocationCounter counter;
  Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Identity();
  Eigen::Matrix<double, 6, 1> b = a * Eigen::Matrix<double, 6, 1>::Ones();
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(b.sum(), 6.0);
}

TEST(AllocationCounter, NestsAndRestores) {
  AllocationCounter outer;
  {
    AllocationCounter inner;
    std::vector<int> v(10);
    EXPECT_EQ(inner.count(), 1u);
  }
  std::vector<int> w(10);
  EXPECT_EQ(outer.count(), 2u);
}
