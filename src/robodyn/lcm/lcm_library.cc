// lcm_library.h: dlopen of liblcm on first use.
#include "robodyn/lcm/lcm_library.h"

#include <dlfcn.h>

#include <string>

#include "robodyn/common/error.h"

namespace robodyn::lcm {
namespace {

// The soname of Debian's liblcm1 (the ABI robodyn is built against).
constexpr const char* kLibraryName = "liblcm.so.1";

template <typename F>
void resolve(void* handle, const char* symbol, F& out) {
  void* address = dlsym(handle, symbol);
  if (!address) throw Error(std::string(kLibraryName) + " has no symbol " + symbol);
  out = reinterpret_cast<F>(address);
}

LcmLibrary load() {
  void* handle = dlopen(kLibraryName, RTLD_NOW | RTLD_LOCAL);
  if (!handle)
    throw Error(std::string("cannot load ") + kLibraryName + " (install liblcm1): " + dlerror());
  LcmLibrary lib{};
  resolve(handle, "lcm_create", lib.create);
  resolve(handle, "lcm_destroy", lib.destroy);
  resolve(handle, "lcm_subscribe", lib.subscribe);
  resolve(handle, "lcm_subscription_set_queue_capacity", lib.subscription_set_queue_capacity);
  resolve(handle, "lcm_publish", lib.publish);
  resolve(handle, "lcm_handle_timeout", lib.handle_timeout);
  return lib;
}

}  // namespace

const LcmLibrary& lcm_library() {
  static const LcmLibrary library = load();  // C++ guarantees one thread-safe initialization
  return library;
}

}  // namespace robodyn::lcm
