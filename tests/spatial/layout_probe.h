#pragma once
// The sizes of the spatial types as one translation unit sees them (layout_test.cc).
#include <array>
#include <cstddef>

namespace robodyn::layout_probe {
using Sizes = std::array<std::size_t, 4>;
Sizes sizes_seen_with_ndebug();
Sizes sizes_seen_without_ndebug();
}  // namespace robodyn::layout_probe
