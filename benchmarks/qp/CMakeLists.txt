# robodyn-qp-bench: the Atlas-shaped balancing QP re-solved 3000 times (2 ms steps). Ipopt
# (coinor-libipopt-dev), when present, runs beside it as the peer on the same sequence.
add_executable(robodyn-qp-bench qp_bench.cc atlas_like_qp.cc)
target_link_libraries(robodyn-qp-bench PRIVATE robodyn_qp benchmark::benchmark)
set_target_properties(robodyn-qp-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(IPOPT_BENCH QUIET IMPORTED_TARGET ipopt)
endif()
if(IPOPT_BENCH_FOUND)
  target_link_libraries(robodyn-qp-bench PRIVATE PkgConfig::IPOPT_BENCH)
  target_include_directories(robodyn-qp-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/qp)
  target_compile_definitions(robodyn-qp-bench PRIVATE ROBODYN_QP_BENCH_IPOPT=1)
endif()
