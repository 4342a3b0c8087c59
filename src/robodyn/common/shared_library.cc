// shared_library.h: dlopen / dlsym with robodyn's errors.
#include "robodyn/common/shared_library.h"

#include <dlfcn.h>

#include "robodyn/common/error.h"

namespace robodyn {

void* open_shared_library(const char* soname, const char* package, const std::string& purpose) {
  void* handle = dlopen(soname, RTLD_NOW | RTLD_LOCAL);
  if (!handle)
    throw Error(purpose + "cannot load " + soname + " (install " + package + "): " + dlerror());
  return handle;
}

void* find_symbol(void* handle, const char* soname, const char* symbol) {
  void* address = dlsym(handle, symbol);
  if (!address) throw Error(std::string(soname) + " has no symbol " + symbol);
  return address;
}

}  // namespace robodyn
