find_package(GTest REQUIRED)
include(GoogleTest)

# Linked as objects so the malloc interposition always lands in each test executable.
add_library(robodyn_test_support OBJECT support/allocation_counter.cc support/models_dir.cc)
# Only this one object carries the checkout's path (support/models_dir.h says why).
set_source_files_properties(support/models_dir.cc PROPERTIES
                            COMPILE_DEFINITIONS ROBODYN_MODELS_DIR_PATH="${ROBODYN_MODELS_DIR}")
target_include_directories(robodyn_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support
                                                       ${PROJECT_SOURCE_DIR}/src)

# A test folder per module (src/robodyn/modules.txt), then the command line, the peers and installing.
foreach(folder IN LISTS ROBODYN_MODULES ITEMS apps peers install)
  add_subdirectory(${folder})
endforeach()

# The fuzz targets' corpora, replayed by CTest without libFuzzer (tests/fuzz/replay.cmake).
include(fuzz/replay.cmake)

# Layering (docs/design.md#layers): no module includes a header of a higher layer.
add_test(NAME layering COMMAND ${PROJECT_SOURCE_DIR}/tools/check-layering ${PROJECT_SOURCE_DIR}/src/robodyn)
# …and the checker itself refuses upward includes (the scenarios layer included).
add_test(NAME layering_rejects_upward_includes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.sh ${PROJECT_SOURCE_DIR}/tools/check-layering)
