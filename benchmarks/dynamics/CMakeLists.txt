# robodyn-bench: the paper's Table I, robodyn, MuJoCo and (with -DROBODYN_PINOCCHIO_DIR)
# Pinocchio side by side (docs/mujoco_peer.md, docs/dynamics.md).
# Every .cc in this folder is part of it, so robodyn's own rows (BM_robodyn_*) can be added
# as a new file; the custom main (bench_main.cc) prints the comparison table.
file(GLOB ROBODYN_DYNAMICS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(NOT TARGET robodyn_mujoco_peer)
  list(FILTER ROBODYN_DYNAMICS_BENCH_SOURCES EXCLUDE REGEX "mujoco_[^/]*\\.cc$")
endif()
if(NOT TARGET robodyn_pinocchio_peer)
  list(FILTER ROBODYN_DYNAMICS_BENCH_SOURCES EXCLUDE REGEX "pinocchio_[^/]*\\.cc$")
endif()

add_executable(robodyn-bench ${ROBODYN_DYNAMICS_BENCH_SOURCES})
target_include_directories(robodyn-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(robodyn-bench PRIVATE benchmark::benchmark Eigen3::Eigen)
if(TARGET robodyn_mujoco_peer)
  target_link_libraries(robodyn-bench PRIVATE robodyn_mujoco_peer mujoco::mujoco)
endif()
if(TARGET robodyn_pinocchio_peer)
  target_link_libraries(robodyn-bench PRIVATE robodyn_pinocchio_peer)
endif()
target_link_libraries(robodyn-bench PRIVATE robodyn_dynamics)
target_compile_definitions(robodyn-bench PRIVATE ROBODYN_MODELS_DIR="${ROBODYN_MODELS_DIR}")
set_target_properties(robodyn-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
