# Google Benchmark programs (docs/design.md#performance): never timed tests. Each compares against peers
# built in the same run where a peer exists.
find_package(benchmark REQUIRED)
file(GLOB ROBODYN_BENCH_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS ROBODYN_BENCH_DIRS)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
