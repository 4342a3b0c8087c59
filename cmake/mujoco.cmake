# robodyn_find_mujoco(): Debian's MuJoCo (libmujoco-dev) as the imported target mujoco::mujoco,
# global, or nothing when it is not installed. Used by the mjcf module and by peers/.
macro(robodyn_find_mujoco)
  if(NOT TARGET mujoco::mujoco)
    find_package(mujoco QUIET GLOBAL)
  endif()
  if(TARGET mujoco::mujoco)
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
  endif()
endmacro()
