// mujoco_library.h: dlopen of libmujoco on first use.
#include "robodyn/mjcf/mujoco_library.h"

#include <dlfcn.h>

#include <string>

#include "robodyn/common/error.h"

namespace robodyn {
namespace {

// The soname of Debian's libmujoco2.2.2 (the version whose headers robodyn is built with).
constexpr const char* kLibraryName = "libmujoco.so.2.2.2";

template <typename F>
void resolve(void* handle, const char* symbol, F& out) {
  void* address = dlsym(handle, symbol);
  if (!address) throw Error(std::string(kLibraryName) + " has no symbol " + symbol);
  out = reinterpret_cast<F>(address);
}

MujocoLibrary load() {
  void* handle = dlopen(kLibraryName, RTLD_NOW | RTLD_LOCAL);
  if (!handle)
    throw Error(std::string("reading MJCF needs MuJoCo: cannot load ") + kLibraryName +
                " (install libmujoco2.2.2): " + dlerror());
  MujocoLibrary lib{};
  resolve(handle, "mj_loadXML", lib.load_xml);
  resolve(handle, "mj_deleteModel", lib.delete_model);
  resolve(handle, "mj_id2name", lib.id2name);
  return lib;
}

}  // namespace

const MujocoLibrary& mujoco_library() {
  static const MujocoLibrary library = load();  // one thread-safe initialization
  return library;
}

}  // namespace robodyn
