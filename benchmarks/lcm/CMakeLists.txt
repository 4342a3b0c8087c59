# robodyn-lcm-bench: the paper's Figure 5 — control-cycle times of a balancing run with the
# simulator and the controller as two processes over UDP multicast, inside a private
# network namespace; percentiles and an SVG histogram.
add_executable(robodyn-lcm-bench lcm_cycle_bench.cc)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(robodyn-lcm-bench PRIVATE robodyn_lcm nlohmann_json::nlohmann_json)
target_compile_definitions(robodyn-lcm-bench PRIVATE ROBODYN_MODELS_DIR="${ROBODYN_MODELS_DIR}"
                                                     ROBODYN_EXE="$<TARGET_FILE:robodyn>")
add_dependencies(robodyn-lcm-bench robodyn)
set_target_properties(robodyn-lcm-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
