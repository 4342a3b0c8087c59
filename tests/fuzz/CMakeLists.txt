# libFuzzer targets (ROBODYN_FUZZERS=ON with clang; tools/fuzz builds and runs them). Each
# file <name>_fuzzer.cc defines LLVMFuzzerTestOneInput for one input format.
foreach(target IN ITEMS urdf qps state_file msgpack lcm)
  add_executable(fuzz_${target} ${target}_fuzzer.cc)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_include_directories(fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
target_link_libraries(fuzz_urdf PRIVATE robodyn_model)
target_link_libraries(fuzz_qps PRIVATE robodyn_qp)
target_link_libraries(fuzz_state_file PRIVATE robodyn_sim)
target_link_libraries(fuzz_msgpack PRIVATE robodyn_viz)
target_link_libraries(fuzz_lcm PRIVATE robodyn_lcm robodyn_model)
