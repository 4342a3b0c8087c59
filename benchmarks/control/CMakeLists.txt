# robodyn-control-bench: the Atlas standing controller's step (dynamics + QP update + solve)
# and the closed-loop balancing simulation without LCM.
add_executable(robodyn-control-bench atlas_balance_bench.cc)
target_link_libraries(robodyn-control-bench PRIVATE benchmark::benchmark robodyn_control)
target_compile_definitions(robodyn-control-bench PRIVATE ROBODYN_MODELS_DIR="${ROBODYN_MODELS_DIR}")
set_target_properties(robodyn-control-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
