# MJCF through MuJoCo's own compiler (Debian's libmujoco-dev); without MuJoCo the module
# still builds and its loaders throw saying MuJoCo is missing.
include(${PROJECT_SOURCE_DIR}/cmake/mujoco.cmake)
robodyn_find_mujoco()
if(TARGET mujoco::mujoco)
  set(_mjcf_compiler mjcf_mechanism.cc)
  # Linked in the build tree only: an installed librobodyn_mjcf.a is used by the CLI (built
  # here) and needs libmujoco-dev only in a consumer that calls it.
  set(_mjcf_libs $<BUILD_INTERFACE:mujoco::mujoco>)
else()
  message(STATUS "MuJoCo (libmujoco-dev) not found: robodyn reads no MJCF")
  set(_mjcf_compiler mjcf_unavailable.cc)
  set(_mjcf_libs)
endif()
robodyn_module(mjcf SOURCES ${_mjcf_compiler} mjcf_coordinates.cc model_file.cc
               DEPS common spatial model PRIVATE_LIBS ${_mjcf_libs})
