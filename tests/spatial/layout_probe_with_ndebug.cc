// Compiled with NDEBUG: the layout must not change (layout_test.cc).
#ifndef NDEBUG
#define NDEBUG 1
#endif
#include "layout_probe.h"
#include "robodyn/spatial/spatial.h"

namespace robodyn::layout_probe {
Sizes sizes_seen_with_ndebug() {
  return {sizeof(Motion<double>), sizeof(Force<double>), sizeof(Transform<double>), sizeof(FrameTag)};
}
}  // namespace robodyn::layout_probe
