// lcm_library.h: liblcm opened on first use (common/shared_library.h).
#include "robodyn/lcm/lcm_library.h"

#include "robodyn/common/shared_library.h"

namespace robodyn::lcm {
namespace {

// The soname of Debian's liblcm1 (the ABI robodyn is built against).
constexpr const char* kLibraryName = "liblcm.so.1";

LcmLibrary load() {
  void* handle = open_shared_library(kLibraryName, "liblcm1");
  LcmLibrary lib{};
  resolve_symbol(handle, kLibraryName, "lcm_create", lib.create);
  resolve_symbol(handle, kLibraryName, "lcm_destroy", lib.destroy);
  resolve_symbol(handle, kLibraryName, "lcm_subscribe", lib.subscribe);
  resolve_symbol(handle, kLibraryName, "lcm_subscription_set_queue_capacity", lib.subscription_set_queue_capacity);
  resolve_symbol(handle, kLibraryName, "lcm_publish", lib.publish);
  resolve_symbol(handle, kLibraryName, "lcm_handle_timeout", lib.handle_timeout);
  return lib;
}

}  // namespace

const LcmLibrary& lcm_library() {
  static const LcmLibrary library = load();  // C++ guarantees one thread-safe initialization
  return library;
}

}  // namespace robodyn::lcm
