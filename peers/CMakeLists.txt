# Peer libraries wrapped in robodyn's conventions, for cross-checks in tests and
# side-by-side benchmarks (docs/design.md#performance, docs/design.md#tests). Not part of the robodyn library itself.

# Pinocchio (optional, off by default; CI does not build it): a Pinocchio source kit (a folder
# whose CMakeLists.txt defines pinocchio_peer, as the peer kit does) or an installed
# Pinocchio (its pinocchioConfig.cmake under the folder). The kit is compiled with robodyn's
# own flags (build type, ROBODYN_NATIVE), so both sides of robodyn-bench are built alike.
set(ROBODYN_PINOCCHIO_DIR "" CACHE PATH "Pinocchio source kit or install prefix (empty: no Pinocchio rows)")
option(ROBODYN_PINOCCHIO_HEADER_ONLY
       "With a Pinocchio source kit: build only its URDF parser and compile the algorithms inside robodyn's peer TU (about 5x less CPU than the kit's explicit instantiations; the same code and flags)"
       OFF)
if(ROBODYN_PINOCCHIO_DIR)
  if(EXISTS ${ROBODYN_PINOCCHIO_DIR}/CMakeLists.txt AND ROBODYN_PINOCCHIO_HEADER_ONLY)
    include(pinocchio_header_only.cmake)
    set(_pinocchio_target robodyn_pinocchio_parser)
  elseif(EXISTS ${ROBODYN_PINOCCHIO_DIR}/CMakeLists.txt)
    add_subdirectory(${ROBODYN_PINOCCHIO_DIR} ${CMAKE_BINARY_DIR}/pinocchio_peer EXCLUDE_FROM_ALL)
    set(_pinocchio_target pinocchio_peer)
  else()
    find_package(pinocchio REQUIRED CONFIG PATHS ${ROBODYN_PINOCCHIO_DIR} NO_DEFAULT_PATH)
    set(_pinocchio_target pinocchio::pinocchio)
  endif()
  # PinocchioPeer (pinocchio_peer.h): Pinocchio's model of the same URDF, the state
  # conversions, and the calls robodyn-bench times; the only TU that includes Pinocchio.
  add_library(robodyn_pinocchio_peer STATIC pinocchio_peer.cc pinocchio_peer.h)
  target_include_directories(robodyn_pinocchio_peer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(robodyn_pinocchio_peer PUBLIC robodyn_model Eigen3::Eigen
                                               PRIVATE ${_pinocchio_target})
  message(STATUS "Pinocchio rows in robodyn-bench: ${ROBODYN_PINOCCHIO_DIR}")
endif()

include(${PROJECT_SOURCE_DIR}/cmake/mujoco.cmake)
robodyn_find_mujoco()
find_package(tinyxml2 QUIET GLOBAL)
if(NOT TARGET mujoco::mujoco OR NOT tinyxml2_FOUND)
  robodyn_missing_oracle("MuJoCo" "libmujoco-dev and the OpenGL development files its CMake package needs")
  return()
endif()

add_library(robodyn_mujoco_peer STATIC mujoco_peer.cc mujoco_peer.h)
target_include_directories(robodyn_mujoco_peer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(robodyn_mujoco_peer PUBLIC robodyn_common Eigen3::Eigen mujoco::mujoco
                                          PRIVATE tinyxml2::tinyxml2)
