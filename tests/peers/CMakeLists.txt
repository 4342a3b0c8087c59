# Tests of the peer wrappers (peers/): they check the peers against closed forms and the
# URDFs themselves, so robodyn's own dynamics can later be checked against the peers.

# Pinocchio's rows of robodyn-bench compute what robodyn's compute (only with
# -DROBODYN_PINOCCHIO_DIR; CI does not build Pinocchio).
if(TARGET robodyn_pinocchio_peer)
  robodyn_test(robodyn_pinocchio_conventions_tests SOURCES pinocchio_conventions_test.cc
               LIBS robodyn_pinocchio_peer robodyn_dynamics)
  target_include_directories(robodyn_pinocchio_conventions_tests PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks/dynamics)
endif()

if(NOT TARGET robodyn_mujoco_peer)
  return()
endif()
robodyn_test(robodyn_peers_tests
  SOURCES mujoco_peer_acrobot_test.cc mujoco_peer_cartpole_test.cc mujoco_peer_atlas_test.cc
  LIBS robodyn_mujoco_peer mujoco::mujoco tinyxml2::tinyxml2)

# robodyn-bench's comparison table (benchmarks/dynamics/comparison_table.h).
find_package(benchmark QUIET)
if(TARGET benchmark::benchmark)
  robodyn_test(robodyn_bench_table_tests SOURCES comparison_table_test.cc LIBS benchmark::benchmark)
  target_include_directories(robodyn_bench_table_tests PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks/dynamics)
endif()

# The MuJoCo rows of robodyn-bench compute what their names say.
robodyn_test(robodyn_bench_mujoco_rows_tests SOURCES mujoco_rows_test.cc LIBS robodyn_mujoco_peer robodyn_dynamics)
target_include_directories(robodyn_bench_mujoco_rows_tests PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks/dynamics)

# The benchmark program runs and keeps --benchmark_format=json parseable (not a timing test:
# it asserts nothing about times).
if(ROBODYN_BUILD_BENCHMARKS AND TARGET benchmark::benchmark)
  add_test(NAME robodyn_bench_json_smoke
           COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:robodyn-bench>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_json.cmake)
  set_tests_properties(robodyn_bench_json_smoke PROPERTIES TIMEOUT 120)
endif()
