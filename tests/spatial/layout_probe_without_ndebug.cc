// Compiled without NDEBUG: the layout must not change (layout_test.cc).
#undef NDEBUG
#include "layout_probe.h"
#include "robodyn/spatial/spatial.h"

namespace robodyn::layout_probe {
Sizes sizes_seen_without_ndebug() {
  return {sizeof(Motion<double>), sizeof(Force<double>), sizeof(Transform<double>), sizeof(FrameTag)};
}
}  // namespace robodyn::layout_probe
