# One library target per module, lowest layer first (docs/design.md#layers). A module folder is
# picked up as soon as it has a CMakeLists.txt.
foreach(module IN ITEMS common spatial model dynamics contact sim qp viz control lcm scenarios batch scalars)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
