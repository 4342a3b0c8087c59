# robodyn-qp-bench: the Atlas-shaped balancing QP re-solved 3000 times (2 ms steps).
add_executable(robodyn-qp-bench qp_bench.cc atlas_like_qp.cc)
target_link_libraries(robodyn-qp-bench PRIVATE robodyn_qp benchmark::benchmark)
set_target_properties(robodyn-qp-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
