# The lcm module: conversions and the lock-step protocol over memq:// in one process, the
# two-process run over real UDP multicast inside a private network namespace, and the
# in-process `robodyn balance` CLI. CTest names start with "lcm.".
file(GLOB ROBODYN_LCM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
add_executable(robodyn_lcm_tests ${ROBODYN_LCM_TESTS})
target_link_libraries(robodyn_lcm_tests PRIVATE robodyn_test_support robodyn_lcm robodyn_sim robodyn_scenarios GTest::gtest
                                                GTest::gtest_main)
gtest_discover_tests(robodyn_lcm_tests TEST_PREFIX "lcm." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

add_test(NAME lcm.two_processes_udpm_in_namespace
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/two_process_test.sh $<TARGET_FILE:robodyn> ${ROBODYN_MODELS_DIR})
set_tests_properties(lcm.two_processes_udpm_in_namespace PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
# Real time: on-time and late controllers, a killed one, a hung one replaced by hand, a dead simulator.
add_test(NAME lcm.realtime_faults_udpm_in_namespace
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/realtime_faults_test.sh $<TARGET_FILE:robodyn> ${ROBODYN_MODELS_DIR})
set_tests_properties(lcm.realtime_faults_udpm_in_namespace PROPERTIES TIMEOUT 240 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
# The soak, short (20 s; the 10-minute one is robodyn-lcm-bench).
add_test(NAME lcm.soak_20s_udpm_in_namespace
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/soak_test.sh $<TARGET_FILE:robodyn> ${ROBODYN_MODELS_DIR})
set_tests_properties(lcm.soak_20s_udpm_in_namespace PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
add_test(NAME lcm.cli_balance_in_process
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/balance_cli_test.sh $<TARGET_FILE:robodyn> ${ROBODYN_MODELS_DIR})
set_tests_properties(lcm.cli_balance_in_process PROPERTIES TIMEOUT 120)
