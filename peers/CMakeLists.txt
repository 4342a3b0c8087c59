# Peer libraries wrapped in robodyn's conventions, for cross-checks in tests and
# side-by-side benchmarks (docs/design.md#performance, docs/design.md#tests). Not part of the robodyn library itself.
find_package(mujoco QUIET GLOBAL)
find_package(tinyxml2 QUIET GLOBAL)
if(NOT mujoco_FOUND OR NOT tinyxml2_FOUND)
  message(STATUS "MuJoCo or tinyxml2 not found: robodyn_mujoco_peer is not built")
  return()
endif()

# Debian's mujoco::mujoco lists /usr/include/libqhull_r/ as an include directory, which
# exists only when libqhull-dev happens to be installed; MuJoCo's public headers do not
# need it, so keep only the directories that exist.
get_target_property(_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(_mujoco_existing_includes)
foreach(_dir IN LISTS _mujoco_includes)
  if(EXISTS ${_dir})
    list(APPEND _mujoco_existing_includes ${_dir})
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mujoco_existing_includes}")

add_library(robodyn_mujoco_peer STATIC mujoco_peer.cc mujoco_peer.h)
target_include_directories(robodyn_mujoco_peer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(robodyn_mujoco_peer PUBLIC robodyn_common Eigen3::Eigen mujoco::mujoco
                                          PRIVATE tinyxml2::tinyxml2)
