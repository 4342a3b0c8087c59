// Frame tags: which coordinate frame a spatial quantity is expressed in. Checked in debug
// builds (and when ROBODYN_CHECK_FRAMES is defined), compiled away to nothing otherwise, so
// release builds pay neither memory ([[no_unique_address]] of an empty type) nor time.
#pragma once

#include <cassert>
#include <cstdint>

#if !defined(NDEBUG) && !defined(ROBODYN_CHECK_FRAMES)
#define ROBODYN_CHECK_FRAMES 1
#endif

namespace robodyn {

#if defined(ROBODYN_CHECK_FRAMES)
/// A frame identifier (the Mechanism's frame ids; −1 = untagged, matches anything).
struct FrameTag {
  std::int32_t id = -1;
  constexpr FrameTag() = default;
  constexpr explicit FrameTag(std::int32_t i) : id(i) {}
  constexpr bool matches(FrameTag other) const { return id < 0 || other.id < 0 || id == other.id; }
};
#define ROBODYN_FRAME_CHECK(a, b) \
  assert((a).matches(b) && "robodyn: spatial quantities expressed in different frames")
#else
struct FrameTag {
  constexpr FrameTag() = default;
  constexpr explicit FrameTag(std::int32_t) {}
  constexpr bool matches(FrameTag) const { return true; }
};
#define ROBODYN_FRAME_CHECK(a, b) ((void)0)
#endif

}  // namespace robodyn
