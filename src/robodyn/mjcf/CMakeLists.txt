# MJCF through MuJoCo's own compiler (Debian's libmujoco-dev); without MuJoCo the module
# still builds and its loaders throw saying MuJoCo is missing.
include(${PROJECT_SOURCE_DIR}/cmake/mujoco.cmake)
robodyn_find_mujoco()
if(TARGET mujoco::mujoco)
  # libmujoco is not linked: mujoco_library.cc loads it when the first MJCF file is read, so
  # programs that never read MJCF (most `robodyn` commands) do not load it at start-up. Only
  # MuJoCo's headers are needed to build.
  set(_mjcf_compiler mjcf_mechanism.cc mujoco_library.cc)
  get_target_property(_mjcf_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  set(_mjcf_libs)
else()
  message(STATUS "MuJoCo (libmujoco-dev) not found: robodyn reads no MJCF")
  set(_mjcf_compiler mjcf_unavailable.cc)
  set(_mjcf_libs)
endif()
robodyn_module(mjcf SOURCES ${_mjcf_compiler} mjcf_coordinates.cc model_file.cc
               DEPS common spatial model PRIVATE_LIBS ${_mjcf_libs})
if(_mjcf_mujoco_includes)
  target_include_directories(robodyn_mjcf PRIVATE ${_mjcf_mujoco_includes})
endif()
