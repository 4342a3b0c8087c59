// The public data layout does not depend on NDEBUG: a Debug program linking the Release
// libraries (or the other way round) agrees with them on every spatial type's size.
#include <gtest/gtest.h>

#include "layout_probe.h"
#include "robodyn/spatial/spatial.h"

namespace robodyn {
namespace {

TEST(Layout, SpatialTypesHaveTheSameSizeWithAndWithoutNdebug) {
  EXPECT_EQ(layout_probe::sizes_seen_with_ndebug(), layout_probe::sizes_seen_without_ndebug());
}

TEST(Layout, FrameTagsCostNothingUnlessTheBuildChecksFrames) {
  if (ROBODYN_CHECK_FRAMES) GTEST_SKIP() << "configured with ROBODYN_CHECK_FRAMES=ON";
  EXPECT_EQ(sizeof(Motion<double>), 6 * sizeof(double));
  EXPECT_EQ(sizeof(Transform<double>), 12 * sizeof(double));
}

}  // namespace
}  // namespace robodyn
