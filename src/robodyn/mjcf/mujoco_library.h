// MuJoCo's library, loaded when the first MJCF file is read rather than when a program starts.
//
// libmujoco is large: linked at start-up it adds about 1.4 MB of resident memory to every
// `robodyn` command, MJCF or not. Only the three functions the MJCF reader calls are looked
// up; the model itself (mjModel) is read through the header's struct layout.
#pragma once

#include <mujoco/mujoco.h>

namespace robodyn {

struct MujocoLibrary {
  mjModel* (*load_xml)(const char* filename, const mjVFS* vfs, char* error, int error_size);
  void (*delete_model)(mjModel* m);
  const char* (*id2name)(const mjModel* m, int type, int id);
};

/// The loaded library (once, thread-safe, never unloaded). robodyn::Error naming the library
/// and what is missing if it cannot be loaded.
const MujocoLibrary& mujoco_library();

}  // namespace robodyn
