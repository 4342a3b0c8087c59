// Frame tags: which coordinate frame a spatial quantity is expressed in. Checked only in a
// build configured with -DROBODYN_CHECK_FRAMES=ON, compiled away to nothing otherwise, so
// ordinary builds pay neither memory ([[no_unique_address]] of an empty type) nor time.
//
// The choice is a property of the build of the library, never of NDEBUG: robodyn's CMake
// targets (and the installed package) carry ROBODYN_CHECK_FRAMES=0 or 1 as a public
// definition, so a Debug program linking Release libraries sees the same data layout.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>

#ifndef ROBODYN_CHECK_FRAMES
#define ROBODYN_CHECK_FRAMES 0
#endif

namespace robodyn {

#if ROBODYN_CHECK_FRAMES
/// A frame identifier (the Mechanism's frame ids; −1 = untagged, matches anything).
struct FrameTag {
  std::int32_t id = -1;
  constexpr FrameTag() = default;
  constexpr explicit FrameTag(std::int32_t i) : id(i) {}
  constexpr bool matches(FrameTag other) const { return id < 0 || other.id < 0 || id == other.id; }
};

/// The type of a second tag in one struct (Transform's `to`); the same type when checking.
using SecondFrameTag = FrameTag;

/// Stops the program: a frame mismatch is a bug in the caller, not a recoverable error.
[[noreturn]] inline void frame_mismatch(const char* where) {
  std::fprintf(stderr, "robodyn: spatial quantities expressed in different frames (%s)\n", where);
  std::abort();
}
#define ROBODYN_STRINGIFY_LINE(x) #x
#define ROBODYN_LINE_STRING(x) ROBODYN_STRINGIFY_LINE(x)
#define ROBODYN_FRAME_CHECK(a, b) \
  ((a).matches(b) ? (void)0 : ::robodyn::frame_mismatch(__FILE__ ":" ROBODYN_LINE_STRING(__LINE__)))
#else
struct FrameTag {
  constexpr FrameTag() = default;
  constexpr explicit FrameTag(std::int32_t) {}
  constexpr bool matches(FrameTag) const { return true; }
};
/// The type of a second tag in one struct (Transform's `to`). Two members of one empty type
/// must have distinct addresses, so they would cost a byte and its padding (8 bytes on a
/// Transform<double>); members of two different empty types cost nothing.
struct SecondFrameTag {
  constexpr SecondFrameTag() = default;
  constexpr SecondFrameTag(FrameTag) {}
  constexpr operator FrameTag() const { return FrameTag(); }
  constexpr bool matches(FrameTag) const { return true; }
};
#define ROBODYN_FRAME_CHECK(a, b) ((void)0)
#endif

}  // namespace robodyn
