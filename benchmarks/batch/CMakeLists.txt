# robodyn-batch-bench: the batch runner's scaling (Atlas push scenarios per second with 1 and 2
# worker threads) beside the same scenarios run one after the other on one ScenarioRunner, and
# the cost per task from zero-length scenarios.
add_executable(robodyn-batch-bench batch_scaling_bench.cc)
target_link_libraries(robodyn-batch-bench PRIVATE benchmark::benchmark robodyn_batch)
target_compile_definitions(robodyn-batch-bench PRIVATE ROBODYN_MODELS_DIR="${ROBODYN_MODELS_DIR}")
set_target_properties(robodyn-batch-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
