// mujoco_library.h: libmujoco opened on first use (common/shared_library.h).
#include "robodyn/mjcf/mujoco_library.h"

#include "robodyn/common/shared_library.h"

namespace robodyn {
namespace {

// The soname of Debian's libmujoco2.2.2 (the version whose headers robodyn is built with).
constexpr const char* kLibraryName = "libmujoco.so.2.2.2";

MujocoLibrary load() {
  void* handle = open_shared_library(kLibraryName, "libmujoco2.2.2", "reading MJCF needs MuJoCo: ");
  MujocoLibrary lib{};
  resolve_symbol(handle, kLibraryName, "mj_loadXML", lib.load_xml);
  resolve_symbol(handle, kLibraryName, "mj_deleteModel", lib.delete_model);
  resolve_symbol(handle, kLibraryName, "mj_id2name", lib.id2name);
  return lib;
}

}  // namespace

const MujocoLibrary& mujoco_library() {
  static const MujocoLibrary library = load();  // one thread-safe initialization
  return library;
}

}  // namespace robodyn
