# Examples are tests (docs/design.md#module-habits): examples/NN_name.cc, each built and run by CTest with a
# short horizon. Every example links the whole library.
file(GLOB ROBODYN_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/[0-9][0-9]_*.cc)
set(_all_modules)
foreach(module IN LISTS ROBODYN_MODULES)
  list(APPEND _all_modules robodyn_${module})
endforeach()
foreach(source IN LISTS ROBODYN_EXAMPLES)
  get_filename_component(name ${source} NAME_WE)
  add_executable(example_${name} ${source})
  target_link_libraries(example_${name} PRIVATE ${_all_modules})
  # The scalar-type showcases (examples/6x_*, issue 8) also link the scalars module.
  set_target_properties(example_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/examples)
  if(ROBODYN_BUILD_TESTS)
    add_test(NAME example.${name} COMMAND example_${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(example.${name} PROPERTIES TIMEOUT 120 ENVIRONMENT ROBODYN_EXAMPLE_SHORT=1)
  endif()
endforeach()
