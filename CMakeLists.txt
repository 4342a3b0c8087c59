cmake_minimum_required(VERSION 3.25)
project(robodyn VERSION 0.1.0 LANGUAGES CXX)

# Release is the default: -O2 must already be fast (docs/design.md#performance); -march=native is opt-in.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ROBODYN_NATIVE "Compile with -march=native" OFF)
# The sanitizer build (tools/sanitize, run by CI): AddressSanitizer + UndefinedBehaviorSanitizer
# on every target, undefined behaviour fatal.
option(ROBODYN_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# libFuzzer targets (clang only; tools/fuzz configures build-fuzz/ with them and runs them).
option(ROBODYN_FUZZERS "Build the libFuzzer targets in tests/fuzz" OFF)
option(ROBODYN_BUILD_TESTS "Build the tests" ON)
option(ROBODYN_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(ROBODYN_BUILD_EXAMPLES "Build the examples" ON)
option(ROBODYN_BUILD_PYTHON "Build the Python package (needs pybind11-dev, python3-dev, numpy)" ON)
# Without it, a missing oracle or peer (MuJoCo, Ipopt, Chromium, Jupyter) fails the
# `oracles.present` test instead of silently dropping the tests that use it. CI never sets it.
option(ROBODYN_ALLOW_MISSING_ORACLES "Build and pass the tests without the oracles that are missing" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # base_dir makes the cached paths relative, so clones and worktrees in other folders share
  # one cache (a clean-clone CI build then mostly hits it).
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}
      ${CCACHE_PROGRAM})
endif()

# Designated initializers ({.floating = true}) leave the other fields at their defaults on purpose.
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-missing-field-initializers)
if(ROBODYN_NATIVE)
  add_compile_options(-march=native)
endif()
if(ROBODYN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ROBODYN_FUZZERS)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

include(GNUInstallDirs)
include(cmake/robodyn_modules.cmake)
robodyn_read_module_list(${CMAKE_CURRENT_SOURCE_DIR}/src/robodyn/modules.txt)
include(cmake/robodyn.cmake)

# Where the models shipped with the project live (tests and examples use it).
set(ROBODYN_MODELS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/models)

add_subdirectory(src/robodyn)
add_subdirectory(apps)

# Peer libraries (MuJoCo, ...) wrapped for cross-checks in tests and side-by-side benchmarks.
add_subdirectory(peers)

if(ROBODYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ROBODYN_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(ROBODYN_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(ROBODYN_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# Python bindings (issue 9): built only when pybind11, Python and numpy are found (python/
# checks); nothing in the C++ build depends on them.
if(ROBODYN_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(ROBODYN_BUILD_TESTS)
  get_property(_missing GLOBAL PROPERTY ROBODYN_MISSING_ORACLES)
  add_test(NAME oracles.present COMMAND ${CMAKE_COMMAND} "-DMISSING=${_missing}"
           -DALLOWED=${ROBODYN_ALLOW_MISSING_ORACLES} -P ${PROJECT_SOURCE_DIR}/cmake/check_oracles.cmake)
endif()

# cmake --install: libraries, headers, the CLI, models, the CMake package, pkg-config, and
# the Debian package through CPack (docs/install.md).
include(cmake/robodyn_install.cmake)
