# robodyn-viz-bench: set_transform → browser latency at 60 Hz and 1 kHz, replay throughput of
# a large mesh scene to a new browser (headless Debian Chromium), and the server-side cost of
# encoding and queueing. Not run by CTest (benchmarks are never timed tests).
add_executable(robodyn-viz-bench viz_benchmark.cc)
target_link_libraries(robodyn-viz-bench PRIVATE robodyn_viz benchmark::benchmark)
target_compile_definitions(robodyn-viz-bench PRIVATE ROBODYN_MODELS_DIR="${ROBODYN_MODELS_DIR}")
set_target_properties(robodyn-viz-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
