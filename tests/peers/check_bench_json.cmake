# Runs robodyn-bench briefly with --benchmark_format=json: stdout must stay one valid JSON
# document with every MuJoCo row, and the comparison table must go to stderr.
#   cmake -DBENCH=<robodyn-bench> -P check_bench_json.cmake
cmake_minimum_required(VERSION 3.25)
execute_process(COMMAND ${BENCH} --benchmark_min_time=0.001 --benchmark_format=json
                OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "robodyn-bench exited with ${rc}:\n${err}")
endif()
string(JSON count ERROR_VARIABLE json_error LENGTH "${out}" benchmarks)
if(json_error)
  message(FATAL_ERROR "stdout is not Google Benchmark JSON: ${json_error}\n${out}")
endif()
set(names)
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
  string(JSON name GET "${out}" benchmarks ${i} name)
  list(APPEND names ${name})
endforeach()
foreach(row mass_matrix dynamics_bias inverse_dynamics mass_matrix_and_bias
            forward_dynamics_cholesky foot_jacobian)
  if(NOT "BM_mujoco_${row}" IN_LIST names)
    message(FATAL_ERROR "BM_mujoco_${row} missing from the JSON output: ${names}")
  endif()
endforeach()
string(FIND "${err}" "robodyn/mujoco" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the comparison table is not on stderr:\n${err}")
endif()
