# robodyn-sim-bench: real-time factor of Atlas standing under the PD hold on flat ground with
# its 12 foot points, per integrator and step; MuJoCo on the same scene when the peer is built.
add_executable(robodyn-sim-bench atlas_standing_bench.cc strandbeest_walking_bench.cc)
target_link_libraries(robodyn-sim-bench PRIVATE benchmark::benchmark robodyn_sim)
if(TARGET robodyn_mujoco_peer)
  target_sources(robodyn-sim-bench PRIVATE mujoco_standing.cc mujoco_standing.h)
  target_link_libraries(robodyn-sim-bench PRIVATE robodyn_mujoco_peer tinyxml2::tinyxml2)
  target_compile_definitions(robodyn-sim-bench PRIVATE ROBODYN_HAVE_MUJOCO_PEER=1)
endif()
target_compile_definitions(robodyn-sim-bench PRIVATE ROBODYN_MODELS_DIR="${ROBODYN_MODELS_DIR}")
set_target_properties(robodyn-sim-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
if(TARGET robodyn_mujoco_peer AND ROBODYN_BUILD_TESTS)
  add_test(NAME robodyn_sim_bench_standing
           COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:robodyn-sim-bench>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_standing.cmake)
  set_tests_properties(robodyn_sim_bench_standing PROPERTIES TIMEOUT 120)
endif()
